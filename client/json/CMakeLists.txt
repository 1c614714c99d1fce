# rmpd::json — a small streaming JSON writer (the CLI's --json output, the viewer's scene data).
add_library(rmpd_json JsonWriter.cpp)
add_library(rmpd::json ALIAS rmpd_json)
target_include_directories(rmpd_json PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_json PRIVATE rmpd_warnings)
