add_executable(test_core
  EndpointValidityTest.cpp
  MemoizedMotionValidatorTest.cpp
  MiddleOutOrderTest.cpp
  MotionPieceTest.cpp
  SceneDescriptionTest.cpp
  SeededStateSamplerTest.cpp
)
target_link_libraries(test_core PRIVATE rmpd::core GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
