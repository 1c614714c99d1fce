# rmpd-loadgen: the service's load benchmark (overhead, throughput, lost/duplicated results, upload).
# Its command line is a library of its own, so that test_cli tests it without DDS.
add_library(rmpd_loadgen_options STATIC LoadCommandLine.cpp)
target_include_directories(rmpd_loadgen_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_loadgen_options PUBLIC rmpd::client PRIVATE rmpd::cmdline rmpd_warnings)

add_executable(rmpd-loadgen
  LoadGenerator.cpp
  main.cpp
)
target_link_libraries(rmpd-loadgen PRIVATE rmpd_loadgen_options rmpd::client rmpd::problems rmpd_warnings)
