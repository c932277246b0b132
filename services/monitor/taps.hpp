#pragma once
// What the dashboard takes from the samples the monitor already reads, so it adds no
// reader of its own on those topics. Each function runs in Fast DDS's delivery thread,
// inside the loan of a data-sharing sample: it must copy what it keeps at once, never
// block, and not allocate (an unset function costs one test).
#include <functional>

#include "msgs/tweezers.h"

namespace tweezers::monitor {

struct Taps {
  std::function<void(const msgs::Frame&)> frame;
  std::function<void(const msgs::Features&)> features;
  std::function<void(const msgs::ServoStatus&)> servo_status;
  std::function<void(const msgs::GroundTruth&)> ground_truth;
};

}  // namespace tweezers::monitor
