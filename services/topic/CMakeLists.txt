# services/topic: tweezers-topic (list, echo, hz, delay) on a live domain or a recording.
tweezers_add_library(NAME topic
  SOURCES msg_json.cpp topic_stats.cpp
  PUBLIC_DEPS tweezers::msgs tweezers::common)

tweezers_add_executable(NAME tweezers-topic SOURCES topic_main.cpp discovery.cpp
  DEPS tweezers::topic tweezers::mcap tweezers::record_catalog tweezers::runtime
       opencv_core opencv_imgcodecs)
