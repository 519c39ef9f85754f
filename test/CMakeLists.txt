# One GoogleTest executable per layer; test/<layer>/<name>_test.cpp tests src/<layer>/<name>.cpp,
# and test/<layer>/<folder>/<name>_test.cpp src/<layer>/<folder>/<name>.cpp.
function(aerowrench_add_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*/*_test.cpp)
  if(NOT AEROWRENCH_BULLET_EXTENSIONS)
    list(FILTER sources EXCLUDE REGEX "/sim/bullet/")  # the tests of src/sim/bullet/
  endif()
  if(NOT sources)
    return()
  endif()
  set(target aerowrench_${layer}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  # The layer's headers come with the libraries linked (cmake/aerowrench_layers.cmake); test/ for
  # support/.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(${target} PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endfunction()

aerowrench_add_layer_tests(check aerowrench::check)
aerowrench_add_layer_tests(control aerowrench::control)
# MuJoCo (libmujoco-dev) is the independent reference engine of the sim tests only.
find_package(mujoco REQUIRED)
aerowrench_add_layer_tests(sim aerowrench::sim aerowrench::control mujoco::mujoco)
aerowrench_add_layer_tests(runtime aerowrench::runtime Threads::Threads)
aerowrench_add_layer_tests(experiment aerowrench::experiment yaml-cpp)
# The batch tests run the CLI (aerowrench batch, merge, report) as child processes.
target_compile_definitions(aerowrench_experiment_tests PRIVATE
                           AEROWRENCH_BINARY="$<TARGET_FILE:aerowrench>")
add_dependencies(aerowrench_experiment_tests aerowrench)
# The CLI tests run build/<preset>/aerowrench on the bad-input corpus of test/bad_input/.
aerowrench_add_layer_tests(cli yaml-cpp)
# One test per line of the corpus list, discovered when the binary links: an edited list
# rebuilds it, so that new cases are discovered.
set_property(SOURCE cli/bad_input_test.cpp APPEND PROPERTY OBJECT_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/expected_messages.tsv)
target_compile_definitions(aerowrench_cli_tests PRIVATE AEROWRENCH_BINARY="$<TARGET_FILE:aerowrench>")
add_dependencies(aerowrench_cli_tests aerowrench)
# Every URDF of the project through `aerowrench inspect` under valgrind's memcheck, which sees
# inside the uninstrumented TinyXML, urdfdom and assimp; not in the sanitizer builds (memcheck
# cannot run them). Skipped (77) without valgrind, a failure then with
# AEROWRENCH_REQUIRE_VALGRIND=1 (.ci/run). ctest -L memcheck.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  add_test(NAME memcheck.urdf_inputs
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/memcheck/urdf_inputs.sh $<TARGET_FILE:aerowrench>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(memcheck.urdf_inputs PROPERTIES LABELS memcheck SKIP_RETURN_CODE 77
                       TIMEOUT 600)
endif()
# Each layer sees its own headers and those below only (cmake/aerowrench_layers.cmake).
add_subdirectory(structure)
# cmake --install into a fresh prefix, the installed executable, a find_package(aerowrench)
# consumer (test/install_consumer/); needs the whole build.
add_test(NAME install.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
                 -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600)
# experiments/slurm/ on a live local Slurm (scripts/with_slurm.sh starts and stops it; root): the
# sweep as an array, a cancelled task resubmitted, a time limit. Skipped (77) where the cluster
# cannot start, a failure there with AEROWRENCH_REQUIRE_SLURM=1 (.ci/run). ctest -L slurm. Its
# waits are bounded (690 s in all) below TIMEOUT, so a stuck job fails the script, whose exit
# stops the cluster; ctest's timeout would kill with SIGKILL and leave the daemons.
add_test(NAME slurm.sweep_on_slurm
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/with_slurm.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_on_slurm.sh $<TARGET_FILE:aerowrench>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
set_tests_properties(slurm.sweep_on_slurm PROPERTIES LABELS slurm TIMEOUT 900 SKIP_RETURN_CODE 77)
# The replay page (docs/replay.md) in headless Chromium: a CI-made run, no console errors,
# screenshots at two times differ where the arm moved. Skipped (77) without chromium, a
# failure then with AEROWRENCH_REQUIRE_BROWSER=1 (.ci/run). ctest -L browser.
add_test(NAME browser.replay_page
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/replay_page_test.py
                 --aerowrench $<TARGET_FILE:aerowrench> --source ${PROJECT_SOURCE_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/browser_test)
set_tests_properties(browser.replay_page PROPERTIES LABELS browser SKIP_RETURN_CODE 77
                     TIMEOUT 400)
