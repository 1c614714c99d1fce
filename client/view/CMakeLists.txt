# rmpd::view — the 3D viewer's self-contained page (ViewerPage.h). Its script, three.js and
# viewer/src/viewer.js, is bundled by esbuild (npm ci in viewer/, deploy/build.sh) and compiled in as
# a string, so that every page opens offline.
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

add_library(rmpd_view
  ${CMAKE_CURRENT_BINARY_DIR}/ViewerBundle.cpp
  ViewerPage.cpp
)
add_library(rmpd::view ALIAS rmpd_view)
target_include_directories(rmpd_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_view PUBLIC rmpd::core PRIVATE rmpd::arms nlohmann_json::nlohmann_json rmpd_warnings)
