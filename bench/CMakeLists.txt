# Google Benchmark programs: bench/<name>_bench.cpp -> aerowrench_<name>_bench.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(aerowrench_${name} ${source})
  target_link_libraries(aerowrench_${name} PRIVATE aerowrench::experiment aerowrench::runtime
                                                   aerowrench::sim aerowrench::control
                                                   benchmark::benchmark)
  target_compile_definitions(aerowrench_${name} PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The engine bench runs MuJoCo (libmujoco-dev, as the sim tests) beside Bullet, with the URDF
# import helper the tests use (test/support/mujoco_urdf.hpp).
find_package(mujoco REQUIRED)
target_link_libraries(aerowrench_engine_bench PRIVATE mujoco::mujoco)
target_include_directories(aerowrench_engine_bench PRIVATE ${PROJECT_SOURCE_DIR}/test)

# Smoke test per bench binary (ctest -L bench): every benchmark once, one iteration
# (min time 0 s). It fails when the binary exits non-zero (an abort, an exception) or a
# benchmark reports an error (SkipWithError: a failed run or a failed physical check).
if(AEROWRENCH_BUILD_TESTS)
  foreach(source ${bench_sources})
    get_filename_component(name ${source} NAME_WE)
    add_test(NAME bench.${name} COMMAND aerowrench_${name} --benchmark_min_time=0)
    set_tests_properties(bench.${name} PROPERTIES LABELS bench
                                                  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")
  endforeach()
endif()
