# The Python module `aerowrench` (docs/python.md): the compiled part aerowrench._aerowrench
# (src/*.cpp, pybind11) and the pure-Python package (aerowrench/*.py), laid out in the build tree
# as <build>/python/aerowrench/ (PYTHONPATH=<build>/python) and installed as
# <prefix>/${AEROWRENCH_PYTHON_INSTALL_DIR}/aerowrench/.
set(AEROWRENCH_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where cmake --install puts the aerowrench Python package (relative to the prefix)")
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/aerowrench)

file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(aerowrench_python MODULE ${binding_sources})
target_link_libraries(aerowrench_python PRIVATE aerowrench::experiment)
set_target_properties(aerowrench_python PROPERTIES OUTPUT_NAME _aerowrench
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files sit beside the compiled module in the build tree.
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aerowrench/*.py)
set(copied_files)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${package_dir}/${name}
                     DEPENDS ${file} COMMENT "python/aerowrench/${name}")
  list(APPEND copied_files ${package_dir}/${name})
endforeach()
add_custom_target(aerowrench_python_package ALL DEPENDS ${copied_files})
add_dependencies(aerowrench_python aerowrench_python_package)

install(TARGETS aerowrench_python LIBRARY DESTINATION ${AEROWRENCH_PYTHON_INSTALL_DIR}/aerowrench)
install(FILES ${package_files} DESTINATION ${AEROWRENCH_PYTHON_INSTALL_DIR}/aerowrench)

if(AEROWRENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
