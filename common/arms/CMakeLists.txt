# Arms: URDF robots (urdfdom), their kinematics and their collision checks.
find_package(urdfdom REQUIRED)
add_library(rmpd_arms
  ArmCollisionChecker.cpp
  ArmIk.cpp
  ArmMeshes.cpp
  ArmModel.cpp
  ArmScene.cpp
  JointSpace.cpp
  PoseGoal.cpp
  SceneArm.cpp
  Ur5Arm.cpp
  UrdfLoader.cpp
)
add_library(rmpd::arms ALIAS rmpd_arms)
target_include_directories(rmpd_arms PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(rmpd_arms SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(rmpd_arms
  PUBLIC rmpd::core rmpd::geometry rmpd::ompl fcl Eigen3::Eigen
  PRIVATE ${urdfdom_LIBRARIES} rmpd_warnings)
