tweezers_add_fuzzer(NAME fuzz_urdf SOURCES fuzz_urdf.cpp DICT urdf.dict
  LIBS tweezers_model tweezers_common
  SYSTEM urdfdom::urdfdom_model tinyxml2::tinyxml2 console_bridge::console_bridge yaml-cpp)
