# The physical world: URDF -> btMultiBody, rotors, servos. Knows nothing of the controller.
# One folder per concern: model/ (URDF and vehicle file -> Robot, kinematics), world/ (the Bullet
# world, its settings, ground contact), actuators/ (rotors, servos, gripper), aero/ (wrench and
# air-flow disturbances), objects/ (scene objects, grasps); random at the top, shared by all
# (the parameter checks are src/check/'s).
file(GLOB AEROWRENCH_SIM_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/world/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/actuators/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/aero/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/objects/*.cpp)
# bullet/: the subclasses of Bullet 3.24's multibody solver and world (bullet/README.md); without
# them World builds stock Bullet's only. The two files that choose see AEROWRENCH_BULLET_EXTENSIONS.
if(AEROWRENCH_BULLET_EXTENSIONS)
  file(GLOB AEROWRENCH_SIM_BULLET_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/bullet/*.cpp)
  list(APPEND AEROWRENCH_SIM_SOURCES ${AEROWRENCH_SIM_BULLET_SOURCES})
  set(AEROWRENCH_BULLET_EXTENSIONS_VALUE 1)
else()
  set(AEROWRENCH_BULLET_EXTENSIONS_VALUE 0)
endif()
set_source_files_properties(
  world/world.cpp world/world_settings.cpp
  PROPERTIES COMPILE_DEFINITIONS AEROWRENCH_BULLET_EXTENSIONS=${AEROWRENCH_BULLET_EXTENSIONS_VALUE})
if(AEROWRENCH_SIM_SOURCES)
  add_library(aerowrench_sim STATIC ${AEROWRENCH_SIM_SOURCES})
else()
  add_library(aerowrench_sim INTERFACE)
endif()
add_library(aerowrench::sim ALIAS aerowrench_sim)
if(AEROWRENCH_SIM_SOURCES)
  # Orocos KDL (liborocos-kdl-dev): the numeric inverse kinematics of model/arm_kinematics.cpp. Its
  # config defines no target, only orocos_kdl_INCLUDE_DIRS and orocos_kdl_LIBRARIES; kept out of
  # the public headers.
  find_package(orocos_kdl 1.4 REQUIRED)
  # utfcpp (libutfcpp-dev, header-only): model/xml_text.cpp checks a URDF is UTF-8 before TinyXML.
  find_package(utf8cpp 3 REQUIRED)
  aerowrench_layer_includes(aerowrench_sim sim PUBLIC)  # sim only: not control
  target_include_directories(aerowrench_sim PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(aerowrench_sim PUBLIC aerowrench::check PkgConfig::BULLET Eigen3::Eigen
                        PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML assimp::assimp yaml-cpp
                                ${orocos_kdl_LIBRARIES} $<BUILD_INTERFACE:utf8cpp>)
endif()
