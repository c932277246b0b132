tweezers_add_library(NAME trials SOURCES outcome_stats.cpp cycle_stats.cpp plot.cpp report.cpp pipeline_process.cpp
  floor_priority.cpp restarts.cpp progress.cpp run_configs.cpp figures.cpp seed_list.cpp
  readiness.cpp options.cpp diagnostics_tally.cpp run_results.cpp run_output.cpp
  PUBLIC_DEPS tweezers::common PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
# The figures' script, found in the source tree by a build from it, else installed beside bin/.
target_compile_definitions(tweezers_trials PRIVATE
  TWEEZERS_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_trials.py")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_trials.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tweezers)
# --video / --filmstrip without DDS: the overlay, the filmstrip, the frame queue, the MP4
# files and the video thread (video_tap.cpp, in trials_node, is their DDS shell).
tweezers_add_library(NAME trials_video
  SOURCES frame_overlay.cpp filmstrip.cpp frame_queue.cpp video_output.cpp video_sink.cpp
  PUBLIC_DEPS tweezers::common opencv_core opencv_videoio Threads::Threads
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs)
# The runner's DDS side: the trial runner, the trace CSV, the scenario loop, the timer
# floor and the video tap; main.cpp only wires them.
tweezers_add_library(NAME trials_node
  SOURCES runner.cpp trace_writer.cpp truth_frames.cpp scenario_run.cpp timer_floor.cpp
  video_tap.cpp
  PUBLIC_DEPS tweezers::trials tweezers::trials_video tweezers::runtime)
tweezers_add_executable(NAME tweezers-trials SOURCES main.cpp DEPS tweezers::trials_node)
