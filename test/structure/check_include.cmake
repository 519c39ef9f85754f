# Compiles PROBE (-fsyntax-only) with the flags in FLAGS (a target's include directories,
# definitions, options) and checks the outcome: EXPECT=compiles, or EXPECT=fails because the
# first of HEADERS is not found. Run by the structure tests (test/structure/CMakeLists.txt).
#   cmake -DCOMPILER=.. -DSTANDARD=-std=c++20 -DFLAGS=..cmake -DPROBE=..cpp -DEXPECT=..
#         -DHEADERS=a.hpp,b.hpp -DIMPLICIT=/usr/include;.. -P check_include.cmake
cmake_minimum_required(VERSION 3.25)
include(${FLAGS})
string(REPLACE "," ";" HEADERS "${HEADERS}")
set(args ${STANDARD} -fsyntax-only)
# The compiler's own directories (IMPLICIT) are left out, as CMake does: -I/usr/include would
# break libstdc++'s #include_next.
foreach(dir IN LISTS includes)
  if(dir AND NOT dir IN_LIST IMPLICIT)
    list(APPEND args -I${dir})
  endif()
endforeach()
foreach(definition IN LISTS definitions)
  if(definition)
    list(APPEND args -D${definition})
  endif()
endforeach()
list(APPEND args ${options})
execute_process(COMMAND ${COMPILER} ${args} ${PROBE} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE out)
string(REPLACE ";" " " command "${COMPILER} ${args} ${PROBE}")
if(EXPECT STREQUAL "compiles")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${HEADERS} must compile here and did not:\n${command}\n${out}")
  endif()
  message(STATUS "compiles, as it must: ${HEADERS}")
elseif(EXPECT STREQUAL "fails")
  list(GET HEADERS 0 header)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${header} must not be visible here and is (an upward include):\n"
                        "${command}")
  endif()
  string(REGEX REPLACE "([][+.*()^$?|\\\\])" "\\\\\\1" header_re "${header}")
  # gcc: "sim/world/world.hpp: No such file or directory"; clang: "'sim/world/world.hpp' file not found".
  if(NOT out MATCHES "${header_re}'?:? (No such file or directory|file not found)")
    message(FATAL_ERROR "${header}: the compile failed, but not for the missing header:\n"
                        "${command}\n${out}")
  endif()
  message(STATUS "not found, as it must not be: ${header}")
else()
  message(FATAL_ERROR "EXPECT must be compiles or fails, not '${EXPECT}'")
endif()
