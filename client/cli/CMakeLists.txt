# rmpd::cli — the `rmpd` command line (argument parsing, JSON, path files, one source per command)
# as a library, so that its parsing and output are unit-tested; main.cpp only forwards argv.
add_library(rmpd_cli
  CliArguments.cpp
  CliMain.cpp
  PlanCommand.cpp
  ProgressPrinter.cpp
  ResultJson.cpp
  ScenePutCommand.cpp
  SceneSource.cpp
  StatusCommand.cpp
  ViewCommand.cpp
)
add_library(rmpd::cli ALIAS rmpd_cli)
target_include_directories(rmpd_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_cli PUBLIC rmpd::client rmpd::idl rmpd::problems PRIVATE rmpd::cmdline nlohmann_json::nlohmann_json rmpd::files rmpd::arms rmpd::geometry rmpd::view rmpd::tools rmpd_warnings)

add_executable(rmpd_cli_main main.cpp)
set_target_properties(rmpd_cli_main PROPERTIES OUTPUT_NAME rmpd)
target_link_libraries(rmpd_cli_main PRIVATE rmpd::cli rmpd_warnings)
