add_executable(rmpd_scene_benchmark SceneBenchmark.cpp)
target_link_libraries(rmpd_scene_benchmark PRIVATE rmpd::geometry rmpd::problems rmpd_warnings)
