# Each layer's include root (cmake/aerowrench_layers.cmake), proved: a probe compiled with the
# include directories, definitions and options of a layer's target must compile when it includes
# headers of that layer and the layers below, and must fail, on the missing header, when it
# includes a layer above (or, for sim, control). ctest -L structure.

# The compile flags of <target>, written at generate time for check_include.cmake.
function(aerowrench_structure_flags target)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${target}_flags.cmake CONTENT
"set(includes [==[$<TARGET_PROPERTY:${target},INCLUDE_DIRECTORIES>]==])
set(definitions [==[$<TARGET_PROPERTY:${target},COMPILE_DEFINITIONS>]==])
set(options [==[$<TARGET_PROPERTY:${target},COMPILE_OPTIONS>]==])
")
endfunction()

# aerowrench_structure_test(<name> <target> <compiles|fails> <header>...)
function(aerowrench_structure_test name target expect)
  set(probe ${CMAKE_CURRENT_BINARY_DIR}/probes/${name}.cpp)
  list(TRANSFORM ARGN PREPEND "#include \"" OUTPUT_VARIABLE lines)
  list(TRANSFORM lines APPEND "\"\n")
  string(JOIN "" text ${lines})
  file(GENERATE OUTPUT ${probe} CONTENT "// ${name}: ${expect}\n${text}int main() { return 0; }\n")
  string(JOIN "," headers ${ARGN})
  add_test(NAME structure.${name}
           COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                   -DSTANDARD=${CMAKE_CXX20_STANDARD_COMPILE_OPTION}
                   -DFLAGS=${CMAKE_CURRENT_BINARY_DIR}/${target}_flags.cmake -DPROBE=${probe}
                   -DEXPECT=${expect} -DHEADERS=${headers}
                   "-DIMPLICIT=${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_include.cmake)
  set_tests_properties(structure.${name} PROPERTIES LABELS structure TIMEOUT 120)
endfunction()

foreach(target aerowrench_control aerowrench_sim aerowrench_runtime aerowrench_experiment
               aerowrench aerowrench_control_tests)
  aerowrench_structure_flags(${target})
endforeach()

# Light headers where a probe must compile (the build itself compiles the heavy ones); a probe
# that must fail stops at its include.
set(control_h control/angle_wrap.hpp)
set(sim_h sim/random.hpp)
set(runtime_h runtime/waitable_word.hpp)
set(experiment_h experiment/sha256.hpp)
aerowrench_structure_test(control_sees_control aerowrench_control compiles ${control_h})
aerowrench_structure_test(control_not_sim aerowrench_control fails sim/world/world.hpp)
aerowrench_structure_test(control_not_runtime aerowrench_control fails runtime/co_simulation.hpp)
aerowrench_structure_test(sim_sees_sim aerowrench_sim compiles ${sim_h})
aerowrench_structure_test(sim_not_control aerowrench_sim fails control/types.hpp)
aerowrench_structure_test(sim_not_runtime aerowrench_sim fails runtime/co_simulation.hpp)
aerowrench_structure_test(runtime_sees_control_sim_runtime aerowrench_runtime compiles
                          ${control_h} ${sim_h} ${runtime_h})
aerowrench_structure_test(runtime_not_experiment aerowrench_runtime fails experiment/scenario.hpp)
aerowrench_structure_test(experiment_sees_all_below aerowrench_experiment compiles
                          ${control_h} ${sim_h} ${runtime_h} ${experiment_h})
aerowrench_structure_test(experiment_not_cli aerowrench_experiment fails cli/commands.hpp)
# (No light header in src/cli: its own are seen by the build of the executable.)
aerowrench_structure_test(cli_sees_all_below aerowrench compiles ${control_h} ${sim_h}
                          ${runtime_h} ${experiment_h})
# Every layer sees the parameter checks (src/check/, header-only; test/check/ compiles them
# with nothing else).
aerowrench_structure_test(control_sees_check aerowrench_control compiles check/parameter_check.hpp)
aerowrench_structure_test(sim_sees_check aerowrench_sim compiles check/parameter_check.hpp)
# Tests get what their layer gets.
aerowrench_structure_test(control_tests_not_sim aerowrench_control_tests fails sim/world/world.hpp)
