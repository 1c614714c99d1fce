# rmpd::planners — RMPD, cRMPD, the complete cRMPD variant, and the registry that names them all.
add_library(rmpd_planners
  BidirectionalSegmentChecker.cpp
  CostAwareFreeStateSampler.cpp
  Crmpd.cpp
  CrmpdRrt.cpp
  GaussianFreeStateSampler.cpp
  LocalGaussianSampler.cpp
  MidpointCost.cpp
  MidpointDisplacement.cpp
  PathCertifier.cpp
  PlannerParameters.cpp
  PlannerRegistry.cpp
  Rmpd.cpp
  SingleQueryEndpoints.cpp
  Stomp.cpp
)
add_library(rmpd::planners ALIAS rmpd_planners)
target_include_directories(rmpd_planners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_planners PUBLIC rmpd::core rmpd::ompl PRIVATE rmpd_warnings)
