# The Python tests (ctest -L python): each test file under pytest with Debian's interpreter
# (find_pybind11.cmake), the module from the build tree; the bench and the examples as short
# smoke runs (MPLBACKEND=Agg: no display).
set(python_env
    PYTHONPATH=${PROJECT_BINARY_DIR}/python
    AEROWRENCH_BINARY=$<TARGET_FILE:aerowrench>
    AEROWRENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    MPLBACKEND=Agg
    PYTHONDONTWRITEBYTECODE=1)

file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file ${test_files})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${CMAKE_COMMAND} -E env ${python_env}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 300)
endforeach()
# Without gymnasium (not in Debian 12) test_gym.py skips itself: pytest then collects nothing
# and exits 5, which ctest reports as skipped.
set_tests_properties(python.test_gym PROPERTIES SKIP_RETURN_CODE 5)

set(work ${CMAKE_CURRENT_BINARY_DIR}/smoke)
add_test(NAME python.bench_step_loop
         COMMAND ${CMAKE_COMMAND} -E env ${python_env} ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/bench/python/step_loop_bench.py --duration 2 --repeats 1)
add_test(NAME python.example_pd_vs_passivity
         COMMAND ${CMAKE_COMMAND} -E env ${python_env} ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/examples/python/pd_vs_passivity.py --duration 4
                 --out ${work}/pd_vs_passivity)
add_test(NAME python.example_bandwidth_sweep
         COMMAND ${CMAKE_COMMAND} -E env ${python_env} ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/examples/python/estimator_bandwidth_sweep.py --duration 3
                 --values 3 15 --out ${work}/bandwidth_sweep)
add_test(NAME python.example_bandwidth_sweep_batch
         COMMAND ${CMAKE_COMMAND} -E env ${python_env} ${Python3_EXECUTABLE}
                 ${PROJECT_SOURCE_DIR}/examples/python/estimator_bandwidth_sweep.py --batch
                 --jobs 2 --duration 1 --values 3 15 --out ${work}/bandwidth_sweep_batch)
set_tests_properties(python.bench_step_loop python.example_pd_vs_passivity
                     python.example_bandwidth_sweep python.example_bandwidth_sweep_batch
                     PROPERTIES LABELS python TIMEOUT 300)
# The package installed into a scratch prefix imports and runs from there.
add_test(NAME python.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${work}/install
                 -DPYTHON=${Python3_EXECUTABLE} -DPACKAGE_DIR=${AEROWRENCH_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(python.install PROPERTIES LABELS "python;install" TIMEOUT 300)
