# The physical world: URDF -> btMultiBody, rotors, servos. Knows nothing of the controller.
# bullet/: the subclasses of Bullet's multibody solver and world (bullet/README.md).
file(GLOB AEROWRENCH_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bullet/*.cpp)
if(AEROWRENCH_SIM_SOURCES)
  add_library(aerowrench_sim STATIC ${AEROWRENCH_SIM_SOURCES})
else()
  add_library(aerowrench_sim INTERFACE)
endif()
add_library(aerowrench::sim ALIAS aerowrench_sim)
if(AEROWRENCH_SIM_SOURCES)
  # Orocos KDL (liborocos-kdl-dev): the numeric inverse kinematics of arm_kinematics.cpp. Its
  # config defines no target, only orocos_kdl_INCLUDE_DIRS and orocos_kdl_LIBRARIES; kept out of
  # the public headers.
  find_package(orocos_kdl 1.4 REQUIRED)
  target_include_directories(aerowrench_sim PUBLIC ${PROJECT_SOURCE_DIR}/src
                             PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(aerowrench_sim PUBLIC PkgConfig::BULLET Eigen3::Eigen
                        PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML assimp::assimp yaml-cpp
                                ${orocos_kdl_LIBRARIES})
endif()
