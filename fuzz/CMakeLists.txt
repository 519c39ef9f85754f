# libFuzzer targets (clang only): fuzz/<name>_fuzzer.cpp -> aerowrench_<name>_fuzzer. Built by the
# fuzz preset, which compiles the whole project with -fsanitize=address,fuzzer-no-link so the
# parsers are instrumented. scripts/fuzz.sh runs each target for a bounded time.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzzer.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(aerowrench_${name} ${source})
  target_link_libraries(aerowrench_${name} PRIVATE aerowrench::experiment aerowrench::sim)
  target_compile_definitions(aerowrench_${name} PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(aerowrench_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
