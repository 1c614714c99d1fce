add_library(rmpd_core
  CertifiedMotions.cpp
  ContinuousMotionValidator.cpp
  CountingValidityChecker.cpp
  EndpointValidity.cpp
  SafetyCertificates.cpp
  MemoizedMotionValidator.cpp
  MiddleOutMotionValidator.cpp
  MotionKey.cpp
  MotionPiece.cpp
  OccupancyGrid.cpp
  PoseTarget.cpp
  Problem.cpp
  SceneDescription.cpp
  SeededStateSampler.cpp
  SpaceKind.cpp
  TriangleMesh.cpp
)
add_library(rmpd::core ALIAS rmpd_core)
target_include_directories(rmpd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_core PUBLIC rmpd::ompl Eigen3::Eigen PRIVATE rmpd_warnings)
