# Meshes (assimp), FCL collision and the signed distance field of the rigid-body problems.
add_library(rmpd_geometry
  BoxMesh.cpp
  CollisionWitnesses.cpp
  ConvexHull.cpp
  CylinderMesh.cpp
  FarthestPointOrder.cpp
  FieldSlopeMap.cpp
  FclModel.cpp
  MeshLoader.cpp
  MeshScene.cpp
  MeshWelding.cpp
  PointCover.cpp
  RigidPose.cpp
  SignedDistanceField.cpp
  SurfaceCoverage.cpp
  SurfaceSampler.cpp
  TriangleDistance.cpp
)
add_library(rmpd::geometry ALIAS rmpd_geometry)
target_link_libraries(rmpd_geometry
  PUBLIC rmpd::core fcl
  PRIVATE assimp::assimp Qhull::qhull_r rmpd_warnings)
