# The paper's controller and estimator: Eigen only (no Bullet, I/O, clock or threads).
file(GLOB AEROWRENCH_CONTROL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(aerowrench_control STATIC ${AEROWRENCH_CONTROL_SOURCES})
add_library(aerowrench::control ALIAS aerowrench_control)
aerowrench_layer_includes(aerowrench_control control PUBLIC)  # cmake/aerowrench_layers.cmake
target_link_libraries(aerowrench_control PUBLIC aerowrench::check Eigen3::Eigen)
target_compile_features(aerowrench_control PUBLIC cxx_std_20)
