# Every YAML loader; the archives are linked as a group, so only what they reach is pulled.
# The frame grabber's configuration reaches its camera sources, hence Aravis where built.
get_property(frame_grabber_system GLOBAL PROPERTY TWEEZERS_FRAME_GRABBER_SYSTEM_LIBS)
tweezers_add_fuzzer(NAME fuzz_config SOURCES fuzz_config.cpp DICT yaml.dict TIME 20
  LIBS tweezers_servo tweezers_tracker tweezers_sim_frame tweezers_sim_world
       tweezers_sim_render_camera tweezers_sim_render tweezers_monitor tweezers_launch
       tweezers_frame_grabber tweezers_hw_bridge_config tweezers_hw_emulator tweezers_hw_link
       tweezers_hw_safety tweezers_hw_protocol tweezers_model tweezers_common
  SYSTEM urdfdom::urdfdom_model tinyxml2::tinyxml2 console_bridge::console_bridge yaml-cpp
         opencv_videoio opencv_imgcodecs opencv_imgproc opencv_core ${frame_grabber_system}
  DEFINES TWEEZERS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
