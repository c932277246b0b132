#include "services/trials/truth_frames.hpp"

#include <cmath>

namespace tweezers::trials {

Outcome outcome_of(msgs::TrialOutcome o) {
  switch (o) {
    case msgs::OUTCOME_GRASPED:
      return Outcome::kGrasped;
    case msgs::OUTCOME_FLIPPED:
      return Outcome::kFlipped;
    case msgs::OUTCOME_MISSED:
      return Outcome::kMissed;
    case msgs::OUTCOME_DROPPED:
      return Outcome::kDropped;
    case msgs::OUTCOME_TIMEOUT:
      return Outcome::kTimeout;
    case msgs::OUTCOME_LOST:
      return Outcome::kLost;
    default:
      return Outcome::kNoResult;
  }
}

void add_frame(Trajectory& t, const msgs::GroundTruth& g) {
  const double nan = std::nan("");
  t.t.push_back(g.sim_time());
  t.target_u.push_back(g.target_visible() ? g.target_u() : nan);
  t.target_v.push_back(g.target_visible() ? g.target_v() : nan);
  t.tip_u.push_back(g.tip_u());
  t.tip_v.push_back(g.tip_v());
  t.target_x.push_back(g.target_pos().x());
  t.target_z.push_back(g.target_pos().z());
  t.tip_x.push_back(g.tip_pos().x());
  t.tip_z.push_back(g.tip_pos().z());
  t.visible.push_back(g.target_visible() ? 1 : 0);
  t.on_table.push_back(g.tip_on_table() ? 1 : 0);
  t.outcome.push_back(static_cast<int>(g.outcome()));
}

void decide(TrialRecord& r, const msgs::GroundTruth& g) {
  r.outcome = outcome_of(g.outcome());
  if (r.outcome == Outcome::kGrasped && g.first_visible_time() >= 0.0) {
    r.time_to_grasp_s = g.outcome_time() - g.first_visible_time();
  }
}

}  // namespace tweezers::trials
