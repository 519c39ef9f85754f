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
