# rmpd::client — the C++ client library of rmpd servers (rmpd::Client), over rmpd::idl.
#   view/     the 3D viewer's page (three.js bundled from viewer/): `rmpd view`, `rmpd-bench --plot
#             F.html` (added by the top CMakeLists: no DDS)
#   cli/      the `rmpd` command-line client
#   render/   rmpd-render: a path in its scene as SVG (deploy/demo.sh's picture)
#   loadgen/  rmpd-loadgen: service overhead, throughput and lost/duplicated results on loopback
add_library(rmpd_client
  Client.cpp
  PendingRequests.cpp
  ServerDirectory.cpp
)
add_library(rmpd::client ALIAS rmpd_client)
target_include_directories(rmpd_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_client PUBLIC rmpd::idl rmpd::core Threads::Threads PRIVATE rmpd_warnings)

add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(loadgen)
