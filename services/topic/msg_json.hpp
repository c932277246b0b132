#pragma once
// One JSON object per sample for tweezers-topic echo (field names as in idl/tweezers.idl).
// A Frame shows its header only: its pixels go to a PNG with --image.
#include <string>

#include "common/json.hpp"
#include "msgs/tweezers.h"

namespace tweezers::topic {

void to_json(common::JsonWriter& j, const msgs::Trace& m);
void to_json(common::JsonWriter& j, const msgs::Frame& m);
void to_json(common::JsonWriter& j, const msgs::Features& m);
void to_json(common::JsonWriter& j, const msgs::JointState& m);
void to_json(common::JsonWriter& j, const msgs::JointCommand& m);
void to_json(common::JsonWriter& j, const msgs::ServoStatus& m);
void to_json(common::JsonWriter& j, const msgs::GroundTruth& m);
void to_json(common::JsonWriter& j, const msgs::Diagnostics& m);
void to_json(common::JsonWriter& j, const msgs::TrialControl& m);
void to_json(common::JsonWriter& j, const msgs::EStop& m);

template <class T>
std::string json_line(const T& m) {
  common::JsonWriter j;
  to_json(j, m);
  return j.str();
}

}  // namespace tweezers::topic
