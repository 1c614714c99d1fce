# rmpd-bench: the paper's benchmark (Section 4) against OMPL's planners, and its CTest tests.
# The parts live in one library so that the tests can use them; main.cpp is only the command line.

add_library(rmpd_benchmarks
  BenchOptions.cpp
  ContinuousRecheck.cpp
  BenchmarkRunner.cpp
  HtmlPlot.cpp
  JsonReport.cpp
  OmplBenchmarkLog.cpp
  PaperTable.cpp
  PlannerSummary.cpp
  ProgressLine.cpp
  ResultTable.cpp
  SvgPlot.cpp
)
add_library(rmpd::benchmarks ALIAS rmpd_benchmarks)
target_include_directories(rmpd_benchmarks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_benchmarks
  PUBLIC rmpd::core rmpd::planners rmpd::tools rmpd::ompl nlohmann_json::nlohmann_json
  PRIVATE rmpd::cmdline rmpd::geometry rmpd::arms rmpd::view fcl Threads::Threads rmpd_warnings)

add_executable(rmpd-bench main.cpp)
target_link_libraries(rmpd-bench PRIVATE rmpd::benchmarks rmpd::problems spdlog::spdlog rmpd_warnings)

# The independent continuous re-check of saved paths (ContinuousRecheck).
add_executable(rmpd-recheck recheck_main.cpp)
target_link_libraries(rmpd-recheck PRIVATE rmpd::benchmarks rmpd::problems rmpd_warnings)

add_executable(test_benchmarks
  BenchPartsTest.cpp
  BenchSmokeTest.cpp
)
target_link_libraries(test_benchmarks PRIVATE rmpd::benchmarks rmpd::problems GTest::gtest_main rmpd_warnings)
# The smoke test drives the real tool.
target_compile_definitions(test_benchmarks PRIVATE RMPD_BENCH_EXE="$<TARGET_FILE:rmpd-bench>")
add_dependencies(test_benchmarks rmpd-bench)
gtest_discover_tests(test_benchmarks DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
