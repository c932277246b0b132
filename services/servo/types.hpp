#pragma once
// The servo's plain data: what one control step reads and writes. The node copies DDS
// messages into these and back, so the algorithms are tested without DDS. Sizes are
// fixed (kMaxJoints) so a step never allocates.
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace tweezers::servo {

inline constexpr int kMaxJoints = 16;  // msgs::MAX_JOINTS

// Joint-space vectors and the (at most 2-row) image task matrices, with fixed capacity:
// Eigen keeps them on the stack, so resizing them in the loop never allocates.
using JointVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using TaskVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
using TaskMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, kMaxJoints>;
using JointTaskMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, 2>;
using JointMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;

enum class Strategy { kNone, kPlane, kUpward, kDownward };
enum class Contact { kSoftFinger, kPoint, kSliding };
enum class GraspState { kWait, kApproach, kClose, kVerify, kDone, kFailed };
enum class CommandMode { kHold, kVelocity };

const char* to_string(Strategy s) noexcept;
const char* to_string(Contact c) noexcept;
const char* to_string(GraspState g) noexcept;

// One tracked image point [px, px/s].
struct ImagePoint {
  bool valid = false;
  double u = 0.0;
  double v = 0.0;
  double du = 0.0;
  double dv = 0.0;
  double sd_px = 0.0;  // the tracker's 1-sigma position uncertainty per axis
};

// vision/features, reduced to what the servo uses.
struct FeaturesIn {
  std::uint64_t frame_seq = 0;
  std::uint64_t exposure_ns = 0;
  ImagePoint target;
  ImagePoint tip;
};

// hand/joint_state in the model's actuated-joint order.
struct JointStateIn {
  std::uint64_t seq = 0;
  std::uint64_t stamp_ns = 0;
  int count = 0;
  std::array<double, kMaxJoints> q{};
  std::array<double, kMaxJoints> qdot{};
  double grip_opening = 0.0;  // tip gap [m]
  double passive_angle = 0.0;
};

struct CommandOut {
  CommandMode mode = CommandMode::kHold;
  int count = 0;
  std::array<double, kMaxJoints> qdot_d{};
  double grip_force = 0.0;  // requested normal force at the grip [N]
  bool close = false;
};

// Why a step held instead of acting; kOk when it acted.
enum class StepResult {
  kOk,
  kStaleFeatures,    // same or older frame than last step, or too old
  kStaleJointState,  // joint state too old
  kNoTarget,         // nothing to servo on (waiting, done or failed): hold
  kBadInput,         // wrong joint count or non-finite numbers
};
const char* to_string(StepResult r) noexcept;

struct StatusOut {
  Strategy strategy = Strategy::kNone;
  int phase = 1;
  Contact contact = Contact::kSoftFinger;
  GraspState grasp = GraspState::kWait;
  double error_u = 0.0;
  double error_v = 0.0;
  double gain = 0.0;
  double damping = 0.0;
  double min_singular_value = 0.0;
  double grip_force = 0.0;
  std::uint64_t stale_features = 0;
  std::uint64_t saturated = 0;
  const char* reason = "";  // static text: why the grasp failed, empty otherwise
};

}  // namespace tweezers::servo
