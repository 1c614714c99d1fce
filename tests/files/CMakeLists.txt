# Files at rest: the scene store's file format and the .pbtxt scene manifest.
add_executable(test_files
  SceneManifestTest.cpp
  SceneStoreFileTest.cpp
)
target_link_libraries(test_files PRIVATE rmpd::files rmpd::problems GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_files PRIVATE RMPD_SHARED_DIR="${RMPD_SHARED_DIR}")
gtest_discover_tests(test_files DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)
