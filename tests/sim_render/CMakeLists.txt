tweezers_add_test(NAME test_sim_render_coverage SOURCES test_coverage.cpp
  DEPS tweezers::sim_render LABELS unit)
tweezers_add_test(NAME test_sim_render SOURCES test_renderer.cpp test_scene_check.cpp
  DEPS tweezers::sim_render LABELS unit)
tweezers_add_test(NAME test_sim_render_image_io SOURCES test_image_io.cpp
  DEPS tweezers::sim_render opencv_core opencv_imgcodecs LABELS unit)
tweezers_add_test(NAME test_sim_render_no_alloc SOURCES test_no_alloc.cpp
  DEPS tweezers::sim_render tweezers::test_alloc_counter LABELS unit)
tweezers_add_test(NAME test_sim_render_camera SOURCES test_from_camera.cpp
  DEPS tweezers::sim_render_camera LABELS unit)
