# rmpd::cmdline — what the five command lines (rmpd, rmpd-server, rmpd-loadgen, rmpd-bench,
# rmpd-planner-measure) share on top of CLI11: one reading of integers and reals, and parse errors
# turned into the tools' own exit statuses instead of CLI11's.
add_library(rmpd_cmdline
  CommandLine.cpp
  DecimalInteger.cpp
  RealInterval.cpp
)
add_library(rmpd::cmdline ALIAS rmpd_cmdline)
target_include_directories(rmpd_cmdline PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_cmdline PUBLIC CLI11::CLI11 PRIVATE rmpd_warnings)
