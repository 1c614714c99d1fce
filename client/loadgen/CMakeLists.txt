# rmpd-loadgen: the service's load benchmark (overhead, throughput, lost/duplicated results, upload).
add_executable(rmpd-loadgen
  LoadGenerator.cpp
  main.cpp
)
target_link_libraries(rmpd-loadgen PRIVATE rmpd::client rmpd::problems rmpd_warnings)
