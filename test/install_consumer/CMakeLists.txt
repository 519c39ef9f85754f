# A program outside the project that uses an installed aerowrench, as a user's would:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
# Built and run by the install test (test/install_test.cmake).
cmake_minimum_required(VERSION 3.25)
project(aerowrench_consumer LANGUAGES CXX)

find_package(aerowrench 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE aerowrench::experiment)
# The installed data folder, share/aerowrench (set by aerowrenchConfig.cmake).
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${AEROWRENCH_DATA_DIR}")
