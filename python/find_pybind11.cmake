# Finds Debian's Python 3 (with numpy) and pybind11 for python/. Sets AEROWRENCH_PYTHON_FOUND.
# The python3 first on PATH may be another interpreter (pyenv, a venv) without numpy or the
# Debian packages; /usr/bin/python3 is the default when it exists, -DPython3_EXECUTABLE=...
# chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python of the aerowrench module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(AEROWRENCH_PYTHON_FOUND ON)
  # The layers' static libraries are linked into the module, a shared object.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  message(STATUS "aerowrench Python module: ${Python3_EXECUTABLE} (${Python3_VERSION}), "
                 "pybind11 ${pybind11_VERSION}")
else()
  set(AEROWRENCH_PYTHON_FOUND OFF)
  message(STATUS "aerowrench Python module: not built (needs Python 3 and pybind11-dev)")
endif()
