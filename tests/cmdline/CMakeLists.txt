# The command lines' shared pieces (common/cmdline): integer and real syntax, parse errors.
add_executable(test_cmdline CommandLineTest.cpp)
target_link_libraries(test_cmdline PRIVATE rmpd::cmdline GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_cmdline DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
