file(GLOB AEROWRENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(aerowrench ${AEROWRENCH_CLI_SOURCES})
aerowrench_layer_includes(aerowrench cli PRIVATE)  # + every layer (linked)
target_include_directories(aerowrench PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(aerowrench PRIVATE aerowrench::experiment aerowrench::runtime
                                         aerowrench::sim aerowrench::control CLI11::CLI11
                                         nlohmann_json::nlohmann_json)
# The executable sits at the top of the build tree: build/release/aerowrench.
set_target_properties(aerowrench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
