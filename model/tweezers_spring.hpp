#pragma once
// The tweezers as a spring (DESIGN.md 6): the thumbs' squeeze at the grip is the grip's
// normal force F_n and, past a preload, closes the tips linearly until they touch.
//
//   opening(F) = max_opening                              F <= preload
//              = max_opening - (F - preload) / stiffness  preload < F < closed_force
//              = 0                                        F >= closed_force
//   closed_force = preload + stiffness * max_opening
//
// stiffness is per metre of tip gap, with the squeeze applied at the grip.
namespace tweezers::model {

class TweezersSpring {
 public:
  // Throws ModelError unless stiffness > 0, preload >= 0, max_opening > 0.
  TweezersSpring(double stiffness, double preload, double max_opening);

  double stiffness() const { return k_; }              // [N/m]
  double preload() const { return preload_; }          // [N]
  double max_opening() const { return max_opening_; }  // [m]
  double closed_force() const noexcept { return preload_ + k_ * max_opening_; }

  // Tip gap for a squeeze force (negative force counts as none).
  double opening(double squeeze_force) const noexcept;
  // The squeeze that gives a tip gap, clamped to [0, max_opening]: preload for a fully
  // open pair, closed_force for closed tips.
  double squeeze_for_opening(double opening) const noexcept;

 private:
  double k_;
  double preload_;
  double max_opening_;
};

}  // namespace tweezers::model
