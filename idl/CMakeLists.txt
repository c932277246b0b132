# fastddsgen runs at build time; nothing generated is committed.
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen/msgs)
set(idl ${CMAKE_CURRENT_SOURCE_DIR}/tweezers.idl)
set(gen_files ${gen_dir}/tweezers.cxx ${gen_dir}/tweezers.h
              ${gen_dir}/tweezersPubSubTypes.cxx ${gen_dir}/tweezersPubSubTypes.h)
add_custom_command(
  OUTPUT ${gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${gen_dir} ${idl}
  DEPENDS ${idl}
  COMMENT "fastddsgen tweezers.idl"
  VERBATIM)
add_library(tweezers_msgs STATIC ${gen_dir}/tweezers.cxx ${gen_dir}/tweezersPubSubTypes.cxx)
add_library(tweezers::msgs ALIAS tweezers_msgs)
# Generated code is included as "msgs/tweezers.h".
target_include_directories(tweezers_msgs SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/gen>)
target_link_libraries(tweezers_msgs PUBLIC fastcdr fastrtps)
target_compile_features(tweezers_msgs PUBLIC cxx_std_20)
set_target_properties(tweezers_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
install(TARGETS tweezers_msgs EXPORT tweezersTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
