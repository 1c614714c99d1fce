add_executable(test_arms
  ArmCollisionCheckerTest.cpp
  ArmIkTest.cpp
  ArmSceneTest.cpp
  ArmModelTest.cpp
  JointSpaceTest.cpp
  UrdfLoaderTest.cpp
)
target_link_libraries(test_arms PRIVATE rmpd::arms GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_arms DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
