# Planner tests: the contract every planner keeps, RMPD/cRMPD specifics, and narrow passages.
add_library(rmpd_planner_test_scenes STATIC TestScenes.cpp)
target_link_libraries(rmpd_planner_test_scenes PUBLIC rmpd::core PRIVATE rmpd_warnings)

add_executable(test_planners
  PlannerContractTest.cpp
  PlannerMeasureOptionsTest.cpp
  RmpdTest.cpp
  StompTest.cpp
)
target_link_libraries(test_planners
  PRIVATE rmpd::planners rmpd_planner_test_scenes rmpd_planner_measure_options GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_planners DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The narrow-passage problems need the scene loaders (rmpd::problems) and, for Twistycool, the shared
# OMPL.app data; those tests skip when it is absent.
add_executable(test_planners_narrow BoundedCostTest.cpp NarrowPassageTest.cpp PathCertifierTest.cpp)
target_link_libraries(test_planners_narrow
  PRIVATE rmpd::planners rmpd::problems rmpd::tools rmpd_planner_test_scenes GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_planners_narrow PRIVATE RMPD_SHARED_DIR="${RMPD_SHARED_DIR}"
                                                    RMPD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_planners_narrow DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The measuring tool behind the planners' report (not a test): needs the scene loaders. Its command
# line is a library of its own, so that test_planners tests it.
add_library(rmpd_planner_measure_options STATIC PlannerMeasureOptions.cpp)
target_include_directories(rmpd_planner_measure_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_planner_measure_options PRIVATE rmpd::cmdline rmpd_warnings)
add_executable(rmpd-planner-measure PlannerMeasure.cpp)
target_link_libraries(rmpd-planner-measure
  PRIVATE rmpd_planner_measure_options rmpd::planners rmpd::problems rmpd::tools rmpd_warnings)
