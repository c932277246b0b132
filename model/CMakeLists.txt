# tweezers::model — robot geometry, camera and contact physics, DDS-free (README.md).
find_package(tinyxml2 REQUIRED)

tweezers_add_library(NAME model
  SOURCES urdf_loader.cpp robot_model.cpp kinematics.cpp camera.cpp image_jacobian.cpp contact.cpp
          finger_skin.cpp tweezers_spring.cpp grip.cpp tool_params.cpp
  PUBLIC_DEPS Eigen3::Eigen tweezers::common
  PRIVATE_DEPS urdfdom::urdfdom_model tinyxml2::tinyxml2)

add_subdirectory(tools)
