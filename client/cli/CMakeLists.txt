# rmpd::cli — the `rmpd` command line (argument parsing, JSON, path files, one source per command)
# as a library, so that its parsing and output are unit-tested; main.cpp only forwards argv.
# The viewer's script: three.js and viewer/src/viewer.js bundled by esbuild (npm ci in viewer/,
# deploy/build.sh), then compiled in as a string, so that `rmpd view` writes pages that open offline.
set(RMPD_VIEWER_DIR ${PROJECT_SOURCE_DIR}/viewer)
set(RMPD_ESBUILD ${RMPD_VIEWER_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${RMPD_ESBUILD})
  message(FATAL_ERROR "viewer/node_modules is missing: run `npm ci` in viewer/ (deploy/build.sh does)")
endif()
set(RMPD_VIEWER_BUNDLE ${CMAKE_CURRENT_BINARY_DIR}/viewer.bundle.js)
add_custom_command(OUTPUT ${RMPD_VIEWER_BUNDLE}
  COMMAND ${RMPD_ESBUILD} ${RMPD_VIEWER_DIR}/src/viewer.js --bundle --minify --format=iife --target=es2020
          --log-level=warning --outfile=${RMPD_VIEWER_BUNDLE}
  WORKING_DIRECTORY ${RMPD_VIEWER_DIR}
  DEPENDS ${RMPD_VIEWER_DIR}/src/viewer.js ${RMPD_VIEWER_DIR}/package-lock.json
  COMMENT "Bundling the viewer (three.js + viewer/src/viewer.js)")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ViewerBundle.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${RMPD_VIEWER_BUNDLE} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/ViewerBundle.cpp
          -DNAME=kViewerBundle -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedText.cmake
  DEPENDS ${RMPD_VIEWER_BUNDLE} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedText.cmake)

add_library(rmpd_cli
  ${CMAKE_CURRENT_BINARY_DIR}/ViewerBundle.cpp
  CliArguments.cpp
  CliMain.cpp
  JsonWriter.cpp
  PathFile.cpp
  PlanCommand.cpp
  ProgressPrinter.cpp
  ResultJson.cpp
  ScenePutCommand.cpp
  SceneSource.cpp
  StatusCommand.cpp
  ViewCommand.cpp
  ViewerPage.cpp
)
add_library(rmpd::cli ALIAS rmpd_cli)
target_include_directories(rmpd_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_cli PUBLIC rmpd::client rmpd::idl rmpd::problems PRIVATE rmpd::tools rmpd_warnings)

add_executable(rmpd_cli_main main.cpp)
set_target_properties(rmpd_cli_main PROPERTIES OUTPUT_NAME rmpd)
target_link_libraries(rmpd_cli_main PRIVATE rmpd::cli rmpd_warnings)
