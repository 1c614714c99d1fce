# rmpd::render — a planned path drawn in its scene as SVG (no graphics dependency); rmpd-render.
add_library(rmpd_render
  PathSvg.cpp
)
add_library(rmpd::render ALIAS rmpd_render)
target_include_directories(rmpd_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_render PUBLIC rmpd::core PRIVATE rmpd::arms rmpd_warnings)

add_executable(rmpd-render main.cpp)
target_link_libraries(rmpd-render PRIVATE rmpd::render rmpd::cli rmpd_warnings)
