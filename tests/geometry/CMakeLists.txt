add_executable(test_geometry
  BoundedClearanceTest.cpp
  ClearanceOracleTest.cpp
  ConvexHullTest.cpp
  CollisionWitnessesTest.cpp
  FarthestPointOrderTest.cpp
  FieldSlopeMapTest.cpp
  MeshLoaderTest.cpp
  MeshSceneTest.cpp
  PointCoverTest.cpp
  SignAgreementTest.cpp
  SignedDistanceFieldTest.cpp
  SurfaceCoverageTest.cpp
  TriangleDistanceTest.cpp
)
target_link_libraries(test_geometry PRIVATE rmpd::geometry rmpd::problems Threads::Threads GTest::gtest_main rmpd_warnings)
target_compile_definitions(test_geometry PRIVATE RMPD_SHARED_DIR="${RMPD_SHARED_DIR}")
gtest_discover_tests(test_geometry DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)

# Not a test: build times, memory, sign agreement and per-state costs, printed (see the source).
add_executable(rmpd_scene_benchmark SceneBenchmark.cpp)
target_link_libraries(rmpd_scene_benchmark PRIVATE rmpd::geometry rmpd::problems rmpd_warnings)
