# Scene loaders (OMPL.app .cfg, bitmaps, the built-in scenes) and buildProblem().
add_library(rmpd_problems
  AppleTree.cpp
  BuiltinScenes.cpp
  OmplAppConfig.cpp
  ProblemBuilder.cpp
  PruningScene.cpp
  SceneLoader.cpp
)
add_library(rmpd::problems ALIAS rmpd_problems)
target_link_libraries(rmpd_problems
  PUBLIC rmpd::core
  PRIVATE rmpd::geometry rmpd::bitmap rmpd::arms rmpd_warnings)
