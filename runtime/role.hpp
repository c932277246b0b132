#pragma once
// Topic roles: each maps to one writer and one reader profile in config/qos/tweezers.xml,
// so QoS lives in XML, not in code (DESIGN.md section 4).
#include <string>

namespace tweezers::runtime {

enum class Role { kFrames, kFeatures, kState, kCommand, kStatus, kDiagnostics, kEvents };

const char* role_name(Role role) noexcept;
inline std::string writer_profile(Role role) {
  return std::string(role_name(role)) + "_writer";
}
inline std::string reader_profile(Role role) {
  return std::string(role_name(role)) + "_reader";
}

// The pipeline's topic names (DESIGN.md section 4).
namespace topics {
inline constexpr const char* kFrame = "camera/frame";
inline constexpr const char* kFeatures = "vision/features";
inline constexpr const char* kJointState = "hand/joint_state";
inline constexpr const char* kJointCommand = "hand/joint_command";
inline constexpr const char* kServoStatus = "servo/status";
inline constexpr const char* kGroundTruth = "sim/ground_truth";
inline constexpr const char* kDiagnostics = "system/diagnostics";
inline constexpr const char* kTrial = "system/trial";
inline constexpr const char* kEStop = "hand/estop";
}  // namespace topics

}  // namespace tweezers::runtime
