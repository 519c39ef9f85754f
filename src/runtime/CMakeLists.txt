# Co-simulation: sensors, zero-order hold, lockstep controller thread, logging; faults/: one file
# pair per fault type (faults/fault.hpp).
file(GLOB AEROWRENCH_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/faults/*.cpp)
if(AEROWRENCH_RUNTIME_SOURCES)
  add_library(aerowrench_runtime STATIC ${AEROWRENCH_RUNTIME_SOURCES})
  aerowrench_layer_includes(aerowrench_runtime runtime PUBLIC)  # + control, sim (linked)
  target_link_libraries(aerowrench_runtime PUBLIC aerowrench::control aerowrench::sim
                        Threads::Threads)
else()
  add_library(aerowrench_runtime INTERFACE)
  target_link_libraries(aerowrench_runtime INTERFACE aerowrench::control aerowrench::sim)
endif()
add_library(aerowrench::runtime ALIAS aerowrench_runtime)
