#pragma once
// The timer floor's priority: the runner's 1 kHz sleep loop runs at the pipeline's top
// SCHED_FIFO priority, so its lateness is what the pipeline's threads can expect.
#include <string>

namespace tweezers::trials {

// The highest rt_priority an enabled process of the launch file has (0 when none has
// one). Throws common::ConfigError naming the file and line when the file is bad.
int top_rt_priority(const std::string& launch_file);

}  // namespace tweezers::trials
