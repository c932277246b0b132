# services/monitor: statistics on plain data (tweezers::monitor, no DDS) and the
# tweezers-monitor node that feeds them from every topic.
tweezers_add_library(NAME monitor
  SOURCES histogram.cpp stages.cpp deadline.cpp config.cpp report.cpp prometheus.cpp
          http_server.cpp liveliness_log.cpp
  PUBLIC_DEPS tweezers::common Threads::Threads)

tweezers_add_executable(NAME tweezers-monitor SOURCES main.cpp topics.cpp
  DEPS tweezers::monitor tweezers::runtime)
