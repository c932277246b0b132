// The project's topics and the IDL struct each carries (config/qos and idl/tweezers.idl),
// shared by the reference writer (write.js) and the reference reader's check (check.js).
const TOPIC_TYPES = {
  "camera/frame": "Frame",
  "vision/features": "Features",
  "hand/joint_state": "JointState",
  "hand/joint_command": "JointCommand",
  "servo/status": "ServoStatus",
  "sim/ground_truth": "GroundTruth",
  "system/diagnostics": "Diagnostics",
  "system/trial": "TrialControl",
  "hand/estop": "EStop",
};

module.exports = { TOPIC_TYPES };
