# Scenarios, trajectories, metrics, runner, batches, plots.
file(GLOB AEROWRENCH_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(AEROWRENCH_EXPERIMENT_SOURCES)
  add_library(aerowrench_experiment STATIC ${AEROWRENCH_EXPERIMENT_SOURCES})
  aerowrench_layer_includes(aerowrench_experiment experiment PUBLIC)  # + runtime and below
  target_link_libraries(aerowrench_experiment PUBLIC aerowrench::runtime
                        PUBLIC yaml-cpp nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
  # aerowrench/version.hpp (configured from src/version.hpp.in) for summary.json.
  target_include_directories(aerowrench_experiment PRIVATE ${PROJECT_BINARY_DIR}/generated)
  # data_dir() finds experiments/ and scripts/ at run time, no path compiled in but the install
  # layout's share/aerowrench relative to its bin/ (experiment/data_dir.hpp).
  file(RELATIVE_PATH data_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_DATADIR}/aerowrench)
  set_source_files_properties(data_dir.cpp PROPERTIES COMPILE_DEFINITIONS
                              AEROWRENCH_DATA_FROM_BINDIR="${data_from_bindir}")
else()
  add_library(aerowrench_experiment INTERFACE)
  target_link_libraries(aerowrench_experiment INTERFACE aerowrench::runtime)
endif()
add_library(aerowrench::experiment ALIAS aerowrench_experiment)
