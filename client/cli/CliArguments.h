#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rmpd {

/** A command line the CLI cannot run: wrong command, missing or malformed option. Its message
 * names the option and what was expected; the CLI prints it with the usage and exits with 2. */
class UsageError : public std::invalid_argument {
 public:
  explicit UsageError(const std::string& message, std::string usage = "")
      : std::invalid_argument(message), usage_(std::move(usage)) {}
  /** The help of the command the error is about (rmpd plan's for a bad plan option); empty: cliUsage(). */
  const std::string& usage() const { return usage_; }

 private:
  std::string usage_;
};

/** The parsed command line of `rmpd`. The forms (acceptance checks use them verbatim):
 *   rmpd --domain N scene put (FILE.cfg | FILE.pbtxt | builtin:NAME) [--name NAME] [--version V]
 *   rmpd --domain N plan --scene NAME [--start "v1 v2 ..."] [--goal "..."] [--planner NAME]
 *        [--instances K] [--time T] [--objective length|smoothness] [--seed S] [--json] [--out FILE.path]
 *        [--scene-version V] [--no-post-process] [--margin M] [--server ID] [--progress]
 *   rmpd --domain N status [--json]
 *   rmpd view SCENE PATH [PATH...] --out FILE.html
 * and on every command `--wait S`: how long to wait for a server (and, for `scene put`, for a
 * server to report the scene ready), and `--config FILE`: a Cyclone XML file (deploy/) instead of
 * CYCLONEDDS_URI, and `--security DIR`: a DDS Security identity. Options may come in any order after
 * the command; --domain, --wait, --config and --security also before it. `--help` (or `-h`) on any
 * command prints that command's help (CLI11 writes it from the options' descriptions).
 *
 * Only syntax is checked here: a number must be a number. Whether a value makes sense (a zero
 * budget, a start of the wrong dimension, NaN) is the server's call, so that there is one place that
 * decides and the CLI shows the server's own message. The exceptions are the CLI's own settings:
 * --domain (0..232), --wait ((0, 3600] s) and a scene put's --version (not 0). */
struct CliArguments {
  enum class Command { HELP, SCENE_PUT, PLAN, STATUS, VIEW };

  Command command = Command::HELP;
  int domain = 0;
  std::string configFile;  ///< --config: a Cyclone XML file; empty = CYCLONEDDS_URI
  std::string securityDir;  ///< --security: a DDS Security identity directory; empty = none
  double waitSeconds = 10.0;
  bool json = false;

  // scene put
  std::string sceneSpec;
  std::string sceneName;                      ///< empty = the file's stem or the built-in's name
  std::optional<std::uint64_t> sceneVersion;  ///< put: the version to publish; plan: the version required
  std::vector<std::string> environmentFiles;  ///< put FILE.urdf: the obstacles' meshes, in the arm's frame
  std::string toolLink;                       ///< put FILE.urdf: the link goal poses place

  // plan
  std::string scene;
  std::vector<double> start;  ///< empty = the scene's default query
  std::vector<double> goal;
  std::vector<double> goalPose;      ///< --goal-pose: an arm's goal as x y z qx qy qz qw of its tool
  std::vector<double> approachAxis;  ///< --approach-axis: the tool axis whose roll is free; empty = none
  std::string planner;     ///< empty = the server's default
  unsigned instances = 0;  ///< 0 = the server's default
  double timeBudget = 10.0;
  std::string objective = "length";
  std::uint64_t seed = 0;
  bool postProcess = true;
  double clearanceMargin = 0.0;  ///< --margin: robot padding kept by planning and post-processing
  std::string server;            ///< --server: the server that is to plan it; empty = the less loaded
  bool progress = false;         ///< --progress: stream feedback, a live progress line on stderr
  std::string outFile;  ///< plan: --out FILE.path; view: --out FILE.html

  // view (sceneSpec: builtin:NAME, FILE.cfg or FILE.pbtxt)
  std::vector<std::string> pathFiles;

  std::string helpText;  ///< HELP: the help of the command asked about (`rmpd plan --help`: plan's)
};

/** `args` excludes the program name. Throws UsageError. */
CliArguments parseCliArguments(const std::vector<std::string>& args);

/** The top-level help, printed for `rmpd --help` and after a UsageError that carries no usage. */
std::string cliUsage();

}  // namespace rmpd
