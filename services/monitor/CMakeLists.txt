# services/monitor: statistics on plain data (tweezers::monitor, no DDS) and the
# tweezers-monitor node that feeds them from every topic.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The dashboard's files, built into the binary (web_assets.hpp).
set(web_dir ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_assets
    "/|text/html|${web_dir}/index.html"
    "/dashboard.js|text/javascript|${web_dir}/dashboard.js"
    "/camera.js|text/javascript|${web_dir}/camera.js"
    "/dashboard.css|text/css|${web_dir}/dashboard.css")
set(web_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${web_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${web_assets_cpp} "-DASSETS=${web_assets}"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${web_dir}/index.html ${web_dir}/dashboard.js ${web_dir}/camera.js
          ${web_dir}/dashboard.css
          ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "embedding the monitor's dashboard"
  VERBATIM)

tweezers_add_library(NAME monitor
  SOURCES histogram.cpp stages.cpp deadline.cpp config.cpp report.cpp prometheus.cpp
          dashboard_state.cpp camera_view.cpp web_server.cpp liveliness_log.cpp miss_cause.cpp
          miss_log.cpp miss_json.cpp reader_misses.cpp timer_floor.cpp background_thread.cpp
          stall_log.cpp stall_witness.cpp
          ${web_assets_cpp}
  PUBLIC_DEPS tweezers::common Threads::Threads
  PRIVATE_DEPS PkgConfig::CPPHTTPLIB opencv_core opencv_imgproc opencv_imgcodecs)

tweezers_add_executable(NAME tweezers-monitor SOURCES main.cpp topics.cpp dashboard.cpp
  DEPS tweezers::monitor tweezers::runtime)
