# The client library's parts without DDS: the server directory and the pending-request table.
add_executable(test_client
  PendingRequestsTest.cpp
  ServerDirectoryTest.cpp
)
target_link_libraries(test_client PRIVATE rmpd::client GTest::gtest_main rmpd_warnings)
gtest_discover_tests(test_client DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
