# Scenarios, trajectories, metrics, runner, batches, plots.
file(GLOB AEROWRENCH_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(AEROWRENCH_EXPERIMENT_SOURCES)
  add_library(aerowrench_experiment STATIC ${AEROWRENCH_EXPERIMENT_SOURCES})
  aerowrench_layer_includes(aerowrench_experiment experiment PUBLIC)  # + runtime and below
  target_link_libraries(aerowrench_experiment PUBLIC aerowrench::runtime
                        PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
  # aerowrench/version.hpp (configured from src/version.hpp.in) for summary.json.
  target_include_directories(aerowrench_experiment PRIVATE ${PROJECT_BINARY_DIR}/generated)
  # The default scenario lives in the source tree (experiments/paper/case_a_circle.yaml).
  target_compile_definitions(aerowrench_experiment PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  add_library(aerowrench_experiment INTERFACE)
  target_link_libraries(aerowrench_experiment INTERFACE aerowrench::runtime)
endif()
add_library(aerowrench::experiment ALIAS aerowrench_experiment)
