#pragma once
// A run's trials, scenario after scenario: each trial through the runner (and the video
// tap, when recording), the progress line after each, and per scenario its summary with
// what the nodes counted meanwhile (deadline misses, frames published, the lockstep
// cycle, the end-to-end latency).
#include "runtime/shutdown.hpp"
#include "services/trials/options.hpp"
#include "services/trials/pipeline_process.hpp"
#include "services/trials/run_results.hpp"
#include "services/trials/runner.hpp"
#include "services/trials/video_tap.hpp"

namespace tweezers::trials {

// video and pipeline may be null (no --video; --attach). Stops early on shutdown.
RunResults run_scenarios(const Options& o, Runner& runner, VideoTap* video,
                         PipelineProcess* pipeline, const runtime::ShutdownSignal& shutdown);

}  // namespace tweezers::trials
