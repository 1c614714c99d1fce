add_executable(test_tools
  CornerRelaxerTest.cpp
  EndpointShortcutterTest.cpp
  ParallelPlannerTest.cpp
  PathMetricsTest.cpp
  PathPostProcessorTest.cpp
  PathClearanceTest.cpp
  PathProofTest.cpp
  PathValidityLedgerTest.cpp
  PlanUntilProvedTest.cpp
  InstanceRaceTest.cpp
  SpdlogOutputHandlerTest.cpp
)
target_link_libraries(test_tools PRIVATE rmpd::tools rmpd::bitmap rmpd::planners rmpd::problems spdlog::spdlog Eigen3::Eigen
                                         GTest::gtest_main Threads::Threads rmpd_warnings)
gtest_discover_tests(test_tools DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
