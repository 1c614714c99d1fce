# rmpd::server — the planning service over DDS, thin over rmpd::idl and the planning core.
#   SceneStore       scenes by name and version: validate, build once, persist, replace
#   RequestQueue     bounded, round-robin across clients; RequestTracker: in-flight requests, cancels
#   PendingRequest   one request's exactly-one-answer guarantee; PlanService: the request path
#   WorkerPool       the threads that plan; CoreBudget: the cores their instances share
#   ResultPublisher / StatusPublisher: the writers
#   FleetView, Rendezvous, ClaimBook, ClaimPublisher: one planner per request across servers, failover
#   Server           the DDS participant and receive loop; ServerMain: rmpd-server's main()
add_library(rmpd_server
  ClaimBook.cpp
  ClaimPublisher.cpp
  CoreBudget.cpp
  FeedbackPublisher.cpp
  FleetView.cpp
  PendingRequest.cpp
  PlanService.cpp
  RequestQueue.cpp
  RequestTracker.cpp
  Rendezvous.cpp
  RequestValidator.cpp
  ResultPublisher.cpp
  SceneStore.cpp
  Server.cpp
  ServerIdentity.cpp
  ServerOptions.cpp
  StatusPublisher.cpp
  WorkerPool.cpp
)
add_library(rmpd::server ALIAS rmpd_server)
target_include_directories(rmpd_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_server
  PUBLIC rmpd::idl rmpd::core spdlog::spdlog Threads::Threads
  PRIVATE rmpd::cmdline rmpd::files rmpd::tools rmpd::problems rmpd::planners rmpd_warnings)

add_executable(rmpd-server ServerMain.cpp)
target_link_libraries(rmpd-server PRIVATE rmpd::server rmpd::tools rmpd_warnings)
