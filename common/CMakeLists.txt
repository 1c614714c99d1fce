# The planning core. Knows nothing of DDS. One library per folder:
#   core/      Problem, Scene, plain scene data, the counting validity checker, seeded samplers
#   bitmap/    2D point robot on an occupancy bitmap (exact checks, Euclidean distance transform)
#   geometry/  meshes via assimp, FCL collision, the signed distance field
#   problems/  scene loaders (OMPL.app .cfg, built-in scenes) and buildProblem()
#   planners/  RMPD, cRMPD and the complete cRMPD variant, and the planner registry
#   arms/      URDF arms: kinematics and collision checks
#   files/     files at rest (protobuf): the scene store's files and the .pbtxt scene manifest
#   tools/     post-processing, path metrics, the parallel best-of-N runner, OMPL-to-spdlog logging
#   cmdline/   what the command-line tools share on top of CLI11 (number syntax, parse errors)
add_subdirectory(core)
add_subdirectory(bitmap)
add_subdirectory(geometry)
add_subdirectory(problems)
add_subdirectory(planners)
add_subdirectory(tools)
add_subdirectory(arms)
add_subdirectory(files)
add_subdirectory(cmdline)
