# The install test (ctest -L install): installs the build into a fresh prefix, checks the layout,
# runs the installed executable (it must find share/aerowrench from its own location), then
# configures, builds and runs test/install_consumer/, a find_package(aerowrench) project.
#   cmake -DBUILD_DIR=.. -DSOURCE_DIR=.. -DWORK_DIR=.. -DCONSUMER_DIR=.. -DGENERATOR=..
#         -DMAKE_PROGRAM=.. -DBUILD_TYPE=.. -DCXX_COMPILER=.. -DCXX_FLAGS=.. -DLINKER_FLAGS=..
#         -P install_test.cmake
# WORK_DIR is emptied first; it holds prefix/, out/ and consumer/.
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)
set(data ${prefix}/share/aerowrench)

# Runs a command in ${cwd}; on a non-zero exit prints its output and fails. Its output is in
# <out_var>.
set(cwd ${WORK_DIR})
function(run out_var)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "$ ${shown}")
  string(TIMESTAMP start "%s")
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${cwd} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(TIMESTAMP end "%s")
  math(EXPR seconds "${end} - ${start}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exit ${rc} after ${seconds} s:\n${out}")
  endif()
  message(STATUS "  ok in ${seconds} s")
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(expect_contains text needle what)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: expected '${needle}' in:\n${text}")
  endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

run(out ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(file bin/aerowrench
             lib/libaerowrench_control.a lib/libaerowrench_sim.a lib/libaerowrench_runtime.a
             lib/libaerowrench_experiment.a
             lib/cmake/aerowrench/aerowrenchConfig.cmake
             lib/cmake/aerowrench/aerowrenchConfigVersion.cmake
             lib/cmake/aerowrench/aerowrenchTargets.cmake
             include/aerowrench/control/types.hpp include/aerowrench/sim/world/world.hpp
             include/aerowrench/runtime/co_simulation.hpp include/aerowrench/experiment/runner.hpp
             include/aerowrench/aerowrench/version.hpp
             share/aerowrench/urdf/pelican.urdf share/aerowrench/urdf/pelican.yaml
             share/aerowrench/meshes/pelican_frame.stl
             share/aerowrench/experiments/paper/case_a_circle.yaml
             share/aerowrench/scripts/plot_run.py share/aerowrench/docs/scenario.md
             share/aerowrench/web/replay/replay.js)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()

# No build or source path in the installed binaries (Release: no debug information, whose file
# names are absolute by nature).
if(BUILD_TYPE STREQUAL "Release")
  file(GLOB binaries ${prefix}/bin/* ${prefix}/lib/*.a)
  foreach(path ${SOURCE_DIR} ${BUILD_DIR})
    string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" path_re "${path}")
    foreach(binary ${binaries})
      file(STRINGS ${binary} found REGEX "${path_re}")
      if(found)
        message(FATAL_ERROR "${binary} holds the path ${path}: ${found}")
      endif()
    endforeach()
  endforeach()
  message(STATUS "no source or build path in ${binaries}")
endif()

# The installed executable, run from elsewhere, with no AEROWRENCH_DATA_DIR: it finds its data
# as <prefix>/bin/../share/aerowrench (WORK_DIR sits in the build tree, so the source tree is
# found too, further up: the default scenario it names tells which it took).
set(exe ${CMAKE_COMMAND} -E env --unset=AEROWRENCH_DATA_DIR ${prefix}/bin/aerowrench)
run(out ${exe} --help)
expect_contains("${out}" "run" "aerowrench --help")
run(out ${exe} run --help)
expect_contains("${out}" "${data}/experiments/paper/case_a_circle.yaml"
                "aerowrench run --help (the default scenario)")
run(out ${CMAKE_COMMAND} -E env AEROWRENCH_DATA_DIR=${WORK_DIR}/elsewhere
    ${prefix}/bin/aerowrench run --help)
expect_contains("${out}" "${WORK_DIR}/elsewhere/experiments/paper/case_a_circle.yaml"
                "AEROWRENCH_DATA_DIR=${WORK_DIR}/elsewhere aerowrench run --help")
set(cwd ${prefix})
run(out ${exe} run share/aerowrench/experiments/paper/case_a_circle.yaml --set duration_s=0.5
    --set log.poses=on --out ${WORK_DIR}/out)
# The replay page comes from share/aerowrench/web/replay/.
run(out ${exe} replay ${WORK_DIR}/out --out ${WORK_DIR}/replay)
if(NOT EXISTS ${WORK_DIR}/replay/index.html OR NOT EXISTS ${WORK_DIR}/replay/data.js)
  message(FATAL_ERROR "the installed replay wrote no page:\n${out}")
endif()
set(cwd ${WORK_DIR})
file(READ ${WORK_DIR}/out/summary.json summary)
string(JSON status GET "${summary}" status)
if(NOT status STREQUAL "ok")
  message(FATAL_ERROR "the installed run's status is '${status}':\n${summary}")
endif()

# A consumer project: find_package(aerowrench) against the prefix alone.
run(out ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/consumer -G ${GENERATOR}
    -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_CXX_FLAGS=${CXX_FLAGS}
    -DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${WORK_DIR}/consumer/CMakeCache.txt found REGEX "^aerowrench_DIR:")
expect_contains("${found}" "${prefix}/lib/cmake/aerowrench" "the consumer's aerowrench_DIR")
run(out ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run(out ${WORK_DIR}/consumer/consumer)
message(STATUS "${out}")
expect_contains("${out}" "status ok" "the consumer")
