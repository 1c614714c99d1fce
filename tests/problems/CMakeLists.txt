add_executable(test_problems
  OmplAppConfigTest.cpp
  ProblemBuilderTest.cpp
  PruningSceneTest.cpp
  SceneLoaderTest.cpp
)
target_link_libraries(test_problems PRIVATE rmpd::problems rmpd::geometry rmpd::bitmap rmpd::arms GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_problems PRIVATE RMPD_SHARED_DIR="${RMPD_SHARED_DIR}")
gtest_discover_tests(test_problems DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)
