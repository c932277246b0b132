#pragma once
// The sim node's message conversions: the world's state into hand/joint_state and
// sim/ground_truth, and hand/joint_command into the world's hand command. Plain
// functions over plain data (no participant).
#include <Eigen/Dense>
#include <cstdint>
#include <optional>

#include "model/robot_model.hpp"
#include "msgs/tweezers.h"
#include "sim/world/world.hpp"

namespace tweezers::sim {

msgs::TrialOutcome to_msg(Outcome o) noexcept;
msgs::ContactState to_msg(model::ContactState c) noexcept;
msgs::Vec3 to_msg(const Eigen::Vector3d& v) noexcept;

// Writes c into hand (sized for robot's actuated joints). False, with hand partly
// written, when c does not fit the robot: another model hash or joint count, a
// non-finite or negative value, an unknown mode. hand goes to the world only when true.
bool to_hand_command(const msgs::JointCommand& c, const model::RobotModel& robot,
                     HandCommand& hand) noexcept;

// The world's joints and grip (count, q, qdot, effort, model hash, grip opening and
// force, passive angle); seq, stamp and last_applied are the caller's.
void fill_joint_state(const World& world, const model::RobotModel& robot,
                      msgs::JointState& s) noexcept;

// One frame's ground truth; final_outcome, when given, is the trial's last word (its
// outcome time is then now).
void fill_ground_truth(const Truth& t, std::uint64_t trial_id, std::uint64_t seed,
                       std::uint64_t frame_seq, std::optional<msgs::TrialOutcome> final_outcome,
                       msgs::GroundTruth& g) noexcept;

}  // namespace tweezers::sim
