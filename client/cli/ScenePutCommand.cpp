#include <chrono>
#include <ostream>

#include "client/Client.h"
#include "client/cli/CliCommands.h"
#include "client/cli/SceneSource.h"

namespace rmpd {

namespace {

std::size_t triangleCount(const SceneDescription& scene) {
  std::size_t n = scene.environment.triangles.size();
  for (const auto& part : scene.robot) n += part.triangles.size();
  return n;
}

}  // namespace

int runScenePut(const CliArguments& args, std::ostream& out, std::ostream& err) {
  SceneDescription scene;
  try {
    scene = loadSceneSource(args.sceneSpec, args.sceneName, {args.environmentFiles, args.toolLink});
    scene.validate();
  } catch (const std::exception& e) {
    err << "rmpd: scene '" << args.sceneSpec << "': " << e.what() << '\n';
    return CLI_BAD_INPUT;
  }

  Client client(clientOptions(args));
  try {
    const auto started = std::chrono::steady_clock::now();
    client.waitForServers(std::chrono::duration<double>(args.waitSeconds));
    const std::uint64_t version = args.sceneVersion.value_or(client.nextSceneVersion(scene.name));
    client.putScene(scene, version);
    // The Scene topic is TRANSIENT_LOCAL, but its publisher is this short-lived process: only a
    // server's acknowledgement (its state dir has the scene) makes the upload durable.
    const msg::ServerStatus server =
        client.waitForScene(scene.name, version, std::chrono::duration<double>(args.waitSeconds));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::uint64_t listed = version;
    for (const auto& info : server.scenes)
      if (info.name == scene.name) listed = info.version;
    out << "scene " << scene.name << '@' << version << " ready on server " << server.serverId << " ("
        << toString(scene.space) << ", " << triangleCount(scene) << " triangles, " << seconds << " s)\n";
    if (listed != version)
      out << "note: the server already holds a newer version " << listed << ", which it keeps\n";
  } catch (const SceneRejected& e) {
    err << "rmpd: " << e.what() << '\n';
    return CLI_BAD_INPUT;
  } catch (const ServiceUnavailable& e) {
    err << "rmpd: " << e.what() << '\n';
    return CLI_UNAVAILABLE;
  }
  return CLI_OK;
}

}  // namespace rmpd
