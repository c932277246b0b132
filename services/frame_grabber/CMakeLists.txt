# Camera sources (DDS-free) and the node that publishes them on camera/frame.
set(frame_grabber_sources convert.cpp opencv_sources.cpp config.cpp aravis_settings.cpp
    aravis_factory.cpp genicam_checks.cpp camera_clock.cpp)
# GigE Vision / USB3 Vision cameras through Aravis 0.8 (libaravis-dev; its .pc file also
# needs libusb-1.0-0-dev). Without it the aravis source says it was not built.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ARAVIS QUIET IMPORTED_TARGET aravis-0.8)
endif()
if(ARAVIS_FOUND)
  list(APPEND frame_grabber_sources aravis_session.cpp aravis_configure.cpp aravis_source.cpp)
else()
  message(STATUS "Aravis (aravis-0.8) not found: tweezers-frame-grabber without GigE/USB3 Vision")
endif()
tweezers_add_library(NAME frame_grabber
  SOURCES ${frame_grabber_sources}
  PUBLIC_DEPS tweezers::common opencv_core
  PRIVATE_DEPS opencv_imgproc opencv_imgcodecs opencv_videoio)
# The sources' header exposes cv::VideoCapture.
target_link_libraries(tweezers_frame_grabber PUBLIC opencv_videoio)
if(ARAVIS_FOUND)
  target_link_libraries(tweezers_frame_grabber PUBLIC PkgConfig::ARAVIS)
  target_compile_definitions(tweezers_frame_grabber PUBLIC TWEEZERS_HAVE_ARAVIS)
endif()
# For links that name libraries themselves (fuzz/config: clang++ against archives).
set_property(GLOBAL PROPERTY TWEEZERS_FRAME_GRABBER_SYSTEM_LIBS "${ARAVIS_LINK_LIBRARIES}")

# The node and its command line as a component (component.hpp): tweezers-frame-grabber
# runs it alone, tweezers-container beside others in one process.
tweezers_add_library(NAME frame_grabber_component
  SOURCES component.cpp
  PUBLIC_DEPS tweezers::frame_grabber tweezers::runtime)

tweezers_add_executable(NAME tweezers-frame-grabber SOURCES main.cpp
  DEPS tweezers::frame_grabber_component)
