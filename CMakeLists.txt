cmake_minimum_required(VERSION 3.25)
project(aerowrench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AEROWRENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AEROWRENCH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(AEROWRENCH_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)
# src/sim/bullet/ subclasses Bullet 3.24's multibody solver and world (world.contact_solver:
# project). OFF leaves it and its tests out: stock Bullet classes only (world.contact_solver:
# bullet), the way to build against another Bullet version (src/sim/bullet/README.md).
option(AEROWRENCH_BULLET_EXTENSIONS "Build src/sim/bullet/ (needs Bullet 3.24)" ON)
option(AEROWRENCH_BUILD_PYTHON "Build the Python module when pybind11 is found (python/)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# Double-precision Bullet only: headers and libraries must agree (-DBT_USE_DOUBLE_PRECISION).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
# TinyXML comes with liburdfdom-dev; src/sim reads the joint order and package.xml with it.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto: the scenario's SHA-256 in summary.json
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic)

include(cmake/aerowrench_git_commit.cmake)  # AEROWRENCH_GIT_COMMIT for summary.json
configure_file(src/version.hpp.in ${CMAKE_BINARY_DIR}/generated/aerowrench/version.hpp @ONLY)

include(GNUInstallDirs)
if(AEROWRENCH_BUILD_PYTHON)
  include(python/find_pybind11.cmake)  # AEROWRENCH_PYTHON_FOUND; position-independent libraries
endif()
include(cmake/aerowrench_layers.cmake)  # each layer's include root

add_subdirectory(src)

include(cmake/aerowrench_install.cmake)  # cmake --install: bin, lib, include, share, config

if(AEROWRENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(test)
endif()

if(AEROWRENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(AEROWRENCH_PYTHON_FOUND)
  add_subdirectory(python)  # the aerowrench module (docs/python.md)
endif()

if(AEROWRENCH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
