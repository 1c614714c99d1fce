# rmpd-server's parts without DDS (scene store, queue, tracker, validation, conversions), and the real
# server process on loopback driven by a minimal client on rmpd::idl.
add_executable(test_server
  CdrBoundsTest.cpp
  ConversionsTest.cpp
  PartitionsTest.cpp
  CoreBudgetTest.cpp
  FleetAssignmentTest.cpp
  ServerIdentityTest.cpp
  RequestQueueTest.cpp
  RequestValidatorTest.cpp
  SceneStoreTest.cpp
  ServerOptionsTest.cpp
)
target_link_libraries(test_server PRIVATE rmpd::server rmpd::files rmpd::idl rmpd_idl_wire rmpd::problems rmpd::planners
                                          rmpd::tools GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_server PRIVATE RMPD_SHARED_DIR="${RMPD_SHARED_DIR}"
                                               RMPD_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions")
gtest_discover_tests(test_server DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)

add_executable(test_server_process
  ServerProcess.cpp
  ServerProcessTest.cpp
)
target_link_libraries(test_server_process PRIVATE rmpd::idl rmpd::problems GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_server_process PRIVATE
  RMPD_SERVER_BINARY="$<TARGET_FILE:rmpd-server>"
  RMPD_LOOPBACK_CONFIG="${PROJECT_SOURCE_DIR}/deploy/cyclonedds-loopback.xml")
add_dependencies(test_server_process rmpd-server)
# Each test runs its own server process on its own domain (20..35, below Linux's ephemeral ports: see
# tests/integration/CMakeLists.txt); RUN_SERIAL keeps the 2-core
# machine from running them beside the heavy planning tests.
gtest_discover_tests(test_server_process DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
