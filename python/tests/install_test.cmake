# cmake --install into a fresh prefix, then the installed package, run from elsewhere with only
# PYTHONPATH=<prefix>/<PACKAGE_DIR>: it imports, finds its data in <prefix>/share/aerowrench and
# flies a second of case B.
#   cmake -DBUILD_DIR=.. -DWORK_DIR=.. -DPYTHON=.. -DPACKAGE_DIR=.. -P install_test.cmake
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(script [=[
import aerowrench, pathlib, sys
package = pathlib.Path(aerowrench.__file__).resolve()
prefix = pathlib.Path(sys.argv[1]).resolve()
assert prefix in package.parents, f"imported {package}, not from {prefix}"
assert aerowrench.data_dir() == prefix / "share" / "aerowrench", aerowrench.data_dir()
scenario = aerowrench.load_scenario(aerowrench.data_path("experiments/paper/case_b_pendulum.yaml"),
                                    overrides={"duration_s": 1.0})
summary, log = aerowrench.run(scenario)
assert summary["status"] == "ok", summary["status"]
assert len(log["t_s"]) == 100, len(log["t_s"])  # floor(D / T) rows (docs/log-format.md)
print("installed package ok:", package)
]=])
file(WRITE ${WORK_DIR}/check_install.py "${script}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=AEROWRENCH_DATA_DIR
                        PYTHONPATH=${prefix}/${PACKAGE_DIR} ${PYTHON} ${WORK_DIR}/check_install.py
                        ${prefix}
                WORKING_DIRECTORY ${WORK_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package failed (${rc})")
endif()
