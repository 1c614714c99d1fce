add_executable(test_bitmap
  BitmapImageTest.cpp
  BitmapSceneTest.cpp
  GridMotionValidatorTest.cpp
  Narrow2dMapTest.cpp
)
target_link_libraries(test_bitmap PRIVATE rmpd::bitmap GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_bitmap DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
