cmake_minimum_required(VERSION 3.22)
project(rmpd VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: planning speed is what the benchmark measures.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(RMPD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RMPD_BUILD_SERVICE "Build the DDS service (idl/, server/, client/)" ON)

option(RMPD_FUZZ "Build the libFuzzer targets of tests/fuzz and nothing else's tests (clang only; deploy/fuzz.sh)" OFF)
option(RMPD_WERROR "Treat the project's warnings as errors (deploy/test.sh, and so CI, turns it on)" OFF)
option(RMPD_PRECOMPILED_HEADERS "Precompile the headers most sources include (cmake/RmpdPrecompiledHeaders.cmake)" ON)

# Our own code only: generated IDL and protobuf sources are compiled without it.
add_library(rmpd_warnings INTERFACE)
target_compile_options(rmpd_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(RMPD_WERROR)
  target_compile_options(rmpd_warnings INTERFACE -Werror)
endif()

if(RMPD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RMPD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++, as deploy/fuzz.sh does")
  endif()
  # Everything of ours is instrumented for coverage and checked by ASan and UBSan; the fuzz targets
  # link libFuzzer itself (tests/fuzz).
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(RMPD_BUILD_TESTS OFF)
endif()

find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(assimp REQUIRED)
# Convex hulls of robots (common/geometry/ConvexHull): qhull's reentrant C library.
find_package(Qhull REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Command lines (common/cmdline and the five tools): header-only, Debian's config exports CLI11::CLI11.
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
find_package(Protobuf REQUIRED)

# OMPL 1.5's CMake config exports variables, not a target: wrap it once here.
add_library(rmpd_ompl INTERFACE)
target_include_directories(rmpd_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(rmpd_ompl INTERFACE ${OMPL_LIBRARIES})
add_library(rmpd::ompl ALIAS rmpd_ompl)

add_subdirectory(common)
# No DDS here: the benchmark's HTML plot uses the viewer too.
add_subdirectory(client/view)
if(RMPD_BUILD_SERVICE)
  find_package(CycloneDDS REQUIRED)
  add_subdirectory(idl)
  add_subdirectory(server)
  add_subdirectory(client)
endif()

if(RMPD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
elseif(RMPD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# Last: it gives every target defined above its precompiled header.
if(RMPD_PRECOMPILED_HEADERS)
  include(cmake/RmpdPrecompiledHeaders.cmake)
  rmpd_precompile_headers()
endif()
