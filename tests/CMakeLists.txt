include(GoogleTest)

# Data shared by tests that may use OMPL.app's problems; they skip with a message when it is absent.
set(RMPD_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the project")

# The planning core.
add_subdirectory(core)
add_subdirectory(bitmap)
add_subdirectory(geometry)
add_subdirectory(problems)
add_subdirectory(planners)
add_subdirectory(tools)
add_subdirectory(arms)
add_subdirectory(files)
add_subdirectory(benchmarks)
add_subdirectory(cmdline)

# The DDS service: the server's parts, then the real binaries as processes on loopback.
if(RMPD_BUILD_SERVICE)
  add_subdirectory(server)
  add_subdirectory(client)
  add_subdirectory(integration)
  add_subdirectory(fuzz)
endif()
