# Loopback integration tests: the real rmpd-server and `rmpd` binaries as separate processes, each
# test on a DDS domain id of its own (41..67) and, through a Cyclone discovery tag, invisible to any
# other test run on the machine. Domain ids stay below 102: Cyclone binds fixed ports 7400 + 250 id
# + 0..11, and above that they fall in Linux's ephemeral range (32768..), where another socket can
# already hold one ("failed to bind to ANY:54401: address in use" failed the netns test at id 188). Plus the CLI's and rmpd-loadgen's parsing and the CLI's output (no DDS, fast).
add_executable(test_cli
  CliTest.cpp
  LoadCommandLineTest.cpp
)
target_link_libraries(test_cli PRIVATE rmpd::cli rmpd_loadgen_options nlohmann_json::nlohmann_json GTest::gtest_main
                                       rmpd_warnings)
gtest_discover_tests(test_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_executable(test_integration
  PathCheck.cpp
  Service.cpp
  ServiceBadInputTest.cpp
  ServiceConcurrencyTest.cpp
  ServiceFleetTest.cpp
  ServiceLifecycleTest.cpp
  ServiceNetnsTest.cpp
  ServiceScenesTest.cpp
  ServiceSecurityTest.cpp
  ServiceStreamingTest.cpp
  Subprocess.cpp
  ViewerTest.cpp
  WalledOffScene.cpp
)
target_link_libraries(test_integration PRIVATE rmpd::client rmpd::cli rmpd::problems rmpd::arms rmpd::benchmarks rmpd::tools nlohmann_json::nlohmann_json GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_integration PRIVATE
  RMPD_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  RMPD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RMPD_SHARED_DIR="${RMPD_SHARED_DIR}")
# A client built from the wire contract before PlanFeedback: today's servers must still answer it.
idlc_generate(TARGET rmpd_old_idl_types FILES compat/rmpd_before_feedback.idl BASE_DIR ${PROJECT_SOURCE_DIR})
add_executable(rmpd-test-old-client OldClient.cpp)
target_include_directories(rmpd-test-old-client SYSTEM PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(rmpd-test-old-client PRIVATE rmpd_old_idl_types CycloneDDS::ddsc)
# A secured participant that tries to request and cancel for another client (ServiceSecurity).
add_executable(rmpd-test-impostor Impostor.cpp)
target_link_libraries(rmpd-test-impostor PRIVATE rmpd::idl rmpd_warnings)
# The tests run the binaries: build them with the test.
add_dependencies(test_integration rmpd_cli_main rmpd-server rmpd-test-old-client rmpd-test-impostor)
# Each test starts its own server; TIMEOUT bounds a hung one. Twistycooler plans for up to 60 s.
gtest_discover_tests(test_integration DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 240)
