# Precompiled headers for the project's own C++ targets: OMPL's, Eigen's and the standard library's
# headers, which nearly every source includes and which take much of its compile time, are parsed once
# per build instead of once per source. Two headers are built, one for the tests (with GoogleTest, whose
# definitions only the tests have) and one for the rest, and every target reuses one of them
# (REUSE_FROM), so that the saving is not spent again on a header per target. Targets of generated
# code (IDL, protobuf) are left alone: they do not link rmpd_warnings.

set(RMPD_PRECOMPILED_HEADERS_COMMON
  <algorithm> <chrono> <cmath> <cstdint> <functional> <limits> <memory> <optional> <stdexcept> <string>
  <vector> <Eigen/Core> <Eigen/Geometry> <ompl/base/SpaceInformation.h> <ompl/base/ScopedState.h>
  <ompl/base/Planner.h> <ompl/base/PlannerTerminationCondition.h> <ompl/base/ProblemDefinition.h>
  <ompl/base/spaces/RealVectorStateSpace.h> <ompl/base/spaces/SE2StateSpace.h>
  <ompl/base/spaces/SE3StateSpace.h> <ompl/geometric/PathGeometric.h>)

# Every target defined in `dir` and the directories below it.
function(rmpd_targets_below dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(subdir IN LISTS subdirs)
    rmpd_targets_below("${subdir}" below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(rmpd_precompile_headers)
  set(stub "${CMAKE_BINARY_DIR}/rmpd_pch_stub.cpp")
  file(WRITE "${stub}" "// The source of the targets that only build the precompiled headers.\n")
  add_library(rmpd_pch STATIC "${stub}")
  target_link_libraries(rmpd_pch PRIVATE rmpd::ompl Eigen3::Eigen rmpd_warnings)
  target_precompile_headers(rmpd_pch PRIVATE ${RMPD_PRECOMPILED_HEADERS_COMMON})
  set(have_tests FALSE)
  if(TARGET GTest::gtest)
    set(have_tests TRUE)
    add_library(rmpd_test_pch STATIC "${stub}")
    target_link_libraries(rmpd_test_pch PRIVATE rmpd::ompl Eigen3::Eigen GTest::gtest rmpd_warnings)
    target_precompile_headers(rmpd_test_pch PRIVATE ${RMPD_PRECOMPILED_HEADERS_COMMON} <gtest/gtest.h>)
  endif()

  rmpd_targets_below("${PROJECT_SOURCE_DIR}" targets)
  foreach(target IN LISTS targets)
    if(target STREQUAL "rmpd_pch" OR target STREQUAL "rmpd_test_pch")
      continue()
    endif()
    get_target_property(type ${target} TYPE)
    if(NOT type MATCHES "^(STATIC_LIBRARY|EXECUTABLE)$")
      continue()
    endif()
    get_target_property(links ${target} LINK_LIBRARIES)
    if(NOT "rmpd_warnings" IN_LIST links)
      continue()
    endif()
    if(have_tests AND ("GTest::gtest_main" IN_LIST links OR "GTest::gtest" IN_LIST links))
      target_precompile_headers(${target} REUSE_FROM rmpd_test_pch)
    else()
      target_precompile_headers(${target} REUSE_FROM rmpd_pch)
    endif()
  endforeach()
endfunction()
