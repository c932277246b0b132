#pragma once
// The trace CSV's ground-truth columns beyond the image-plane ones: the grain's and the
// tip's velocities and the passive joint, what the study metrics (services/study) need
// to find slips, the relative speed at closing and the flip margin. A template on the
// GroundTruth type keeps this header free of the generated messages.
#include <ostream>

namespace tweezers::trials {

inline constexpr const char* kTruthExtraHeader =
    ",target_vx,target_vy,target_vz,tip_vx,tip_vy,tip_vz,target_x,target_y,target_z,tip_x,"
    "tip_y,passive_angle,passive_rate";

template <class GroundTruth>
void write_truth_extra(std::ostream& f, const GroundTruth& g) {
  f << ',' << g.target_vel().x() << ',' << g.target_vel().y() << ',' << g.target_vel().z() << ','
    << g.tip_vel().x() << ',' << g.tip_vel().y() << ',' << g.tip_vel().z() << ','
    << g.target_pos().x() << ',' << g.target_pos().y() << ',' << g.target_pos().z() << ','
    << g.tip_pos().x() << ',' << g.tip_pos().y() << ',' << g.passive_angle() << ','
    << g.passive_rate();
}

}  // namespace tweezers::trials
