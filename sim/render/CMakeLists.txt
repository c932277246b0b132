# The frame renderer: plain scene in, mono8 pixels out. No DDS, so the sim node, the
# tracker's tests and the benchmarks all link it directly.
tweezers_add_library(NAME sim_render
  SOURCES coverage.cpp noise_table.cpp renderer.cpp renderer_prepare.cpp scene_check.cpp image_io.cpp
  PRIVATE_DEPS opencv_core opencv_imgcodecs)

# World state -> Scene through model::Camera, for the sim; separate so that linking the
# renderer alone does not pull in model/.
tweezers_add_library(NAME sim_render_camera
  SOURCES from_camera.cpp
  PUBLIC_DEPS tweezers::sim_render tweezers::model)

# Nothing here reads errno after a math call; without this, each sqrt keeps an errno
# branch that stops the per-row shading loops from vectorising.
target_compile_options(tweezers_sim_render PRIVATE -fno-math-errno)
