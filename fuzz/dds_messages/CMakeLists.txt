tweezers_add_fuzzer(NAME fuzz_dds_messages SOURCES fuzz_dds_messages.cpp
  LIBS tweezers_servo_messages tweezers_msgs tweezers_servo tweezers_model tweezers_common
  SYSTEM fastrtps fastcdr urdfdom::urdfdom_model tinyxml2::tinyxml2
         console_bridge::console_bridge yaml-cpp)
