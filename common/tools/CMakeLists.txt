# Shared machinery around the planners: post-processing, path metrics, the parallel best-of-N runner,
# OMPL-to-spdlog logging.
add_library(rmpd_tools
  CornerRelaxer.cpp
  EndpointShortcutter.cpp
  MatrixPathFile.cpp
  ParallelPlanner.cpp
  PathClearance.cpp
  PathMetrics.cpp
  PathPostProcessor.cpp
  PathValidityLedger.cpp
  PlanEventStream.cpp
  PlanUntilProved.cpp
  InstanceRace.cpp
  SpdlogOutputHandler.cpp
)
add_library(rmpd::tools ALIAS rmpd_tools)
target_link_libraries(rmpd_tools
  PUBLIC rmpd::core rmpd::ompl
  PRIVATE rmpd::planners spdlog::spdlog Eigen3::Eigen Threads::Threads rmpd_warnings)
