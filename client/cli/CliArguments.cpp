#include "client/cli/CliArguments.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <limits>
#include <memory>

#include "common/cmdline/CommandLine.h"
#include "common/core/PoseTarget.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace rmpd {

namespace {

using cmdline::DecimalInteger;
using cmdline::RealInterval;

constexpr const char* kKnownCommands = "scene put, plan, status, view";

constexpr const char* kStatesNote =
    "states are in OMPL's matrix format: R2 \"x y\", SE2 \"x y yaw\", SE3 \"x y z qx qy qz qw\".";

constexpr const char* kExitNote =
    "exit status: 0 solved / scene ready / a server seen; 1 the server answered with another status;\n"
    "             2 the command line or a file it names is wrong (usage, unreadable or rejected scene,\n"
    "             unwritable --out); 3 no server, no acknowledgement or answer in time, a DDS failure.";

constexpr const char* kCommonOptionsNote =
    "--domain, --wait, --config and --security (rmpd --help) may also come after the command.";

/** "v1 v2 ..." (spaces or commas) into `values`, each number read as every real option is ("nan" and
 * "inf" too: the server reports them as a bad request). Returns what is wrong, or nothing. */
std::string readStateValues(const std::string& text, std::vector<double>& values) {
  values.clear();
  std::size_t i = 0;
  while (i < text.size()) {
    const auto begin = text.find_first_not_of(" \t,", i);
    if (begin == std::string::npos) break;
    const auto end = text.find_first_of(" \t,", begin);
    const std::string field = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    const auto value = RealInterval::read(field);
    if (!value) return "expects a number, got '" + field + "'";
    values.push_back(*value);
    i = end == std::string::npos ? text.size() : end;
  }
  if (values.empty()) return "expects the state's values, e.g. \"1 2 0\"";
  return {};
}

CLI::Validator stateValues() {
  return CLI::Validator(
      [](std::string& text) {
        std::vector<double> values;
        return readStateValues(text, values);
      },
      "");
}

/** A text option that must not be empty: `what` says what it needs ("a file name"). */
CLI::Validator nonEmpty(const std::string& what) {
  return CLI::Validator([what](std::string& text) { return text.empty() ? "needs " + what : std::string(); },
                        "");
}

/** Texts converted once parsing is done. */
struct StateTexts {
  std::string start;
  std::string goal;
  std::string goalPose;
  std::string approachAxis;
};

/** Every command as a CLI11 app bound to `out`. Subcommands fall through to the top-level app, so that
 * the common options may follow the command; whatever nobody knows lands in the top-level app's
 * extras, which parseCliArguments names itself (unknown command, sub-command or argument). */
std::unique_ptr<CLI::App> makeApp(CliArguments& out, StateTexts& states) {
  auto app = std::make_unique<CLI::App>("rmpd: the command-line client of rmpd servers", "rmpd");
  cmdline::useProjectDefaults(*app);
  app->require_subcommand(0, 1);  // none is named by parseCliArguments, with the known commands
  app->allow_extras();
  app->footer(std::string(kStatesNote) + "\n" + kExitNote);

  // The RTPS port mapping leaves room for domain ids 0..232 only.
  app->add_option("--domain", out.domain, "DDS domain, 0..232 (default 0)")
      ->type_name("N")
      ->transform(DecimalInteger())
      ->check(CLI::Range(0, 232).description(""));
  app->add_option("--wait", out.waitSeconds, "seconds to wait for a server, in (0, 3600] (default 10)")
      ->type_name("S")
      ->check(RealInterval::positive(3600.0));
  app->add_option("--config", out.configFile,
                  "a Cyclone XML, e.g. deploy/cyclonedds-lan.xml (default: CYCLONEDDS_URI)")
      ->type_name("FILE")
      ->check(nonEmpty("a Cyclone XML file"));
  app->add_option("--security", out.securityDir,
                  "DDS Security as the identity in DIR, e.g. PKI/client-1: see\n"
                  "deploy/security/make-pki.sh; the client id is then the identity's name")
      ->type_name("DIR")
      ->check(nonEmpty("an identity directory"));

  auto* scene = app->add_subcommand("scene", "scene commands: scene put");
  scene->require_subcommand(0, 1);  // none is named by parseCliArguments
  scene->fallthrough();
  auto* put = scene->add_subcommand("put", "publish a scene and wait until a server reports it ready");
  put->fallthrough();
  put->footer(std::string(kCommonOptionsNote) + "\n" + kExitNote);
  put->add_option("SCENE", out.sceneSpec,
                  "FILE.cfg (OMPL.app), FILE.pbtxt (a manifest), FILE.urdf (an arm) or builtin:NAME")
      ->required();
  put->add_option("--environment", out.environmentFiles,
                  "FILE.urdf: a mesh of the obstacles, in the arm's root frame (repeatable)")
      ->type_name("MESH")
      ->check(nonEmpty("a mesh file"));
  put->add_option("--tool", out.toolLink, "FILE.urdf: the link goal poses place (its tool)")
      ->type_name("LINK")
      ->check(nonEmpty("a link name"));
  put->add_option("--name", out.sceneName,
                  "the scene's name (default: the file's stem or the built-in's name)")
      ->type_name("NAME")
      ->check(nonEmpty("a scene name"));
  put->add_option_function<std::uint64_t>(
         "--version", [&out](const std::uint64_t& v) { out.sceneVersion = v; },
         "the version to publish, from 1 (default: the next one)")
      ->type_name("V")
      ->transform(DecimalInteger())
      ->check([](const std::string& text) {
        return text == "0" ? std::string("must be positive (0 means 'any' on the wire)") : std::string();
      });

  auto* plan = app->add_subcommand("plan", "plan a path on a server's scene");
  plan->fallthrough();
  plan->footer(std::string(kStatesNote) + "\n" + kCommonOptionsNote + "\n" + kExitNote);
  plan->add_option("--scene", out.scene, "the scene's name")->type_name("NAME")->required();
  plan->add_option("--start", states.start, "the start state (default: the scene's query)")
      ->type_name("\"v1 v2 ...\"")
      ->check(stateValues());
  plan->add_option("--goal", states.goal, "the goal state (give both or neither)")
      ->type_name("\"...\"")
      ->check(stateValues());
  plan->add_option("--goal-pose", states.goalPose,
                   "an arm's goal instead: its tool's pose in the arm's frame (with --start)")
      ->type_name("\"x y z qx qy qz qw\"")
      ->check(stateValues());
  plan->add_option("--approach-axis", states.approachAxis,
                   "with --goal-pose: the tool axis the pose holds, free to roll about it")
      ->type_name("\"x y z\"")
      ->check(stateValues());
  plan->add_option("--planner", out.planner, "the planner (default: the server's)")->type_name("NAME");
  plan->add_option("--instances", out.instances, "planner instances racing (default: the server's)")
      ->type_name("K")
      ->transform(DecimalInteger())
      ->check(CLI::Range(0u, std::numeric_limits<unsigned>::max()).description(""));
  // A number, judged by the server (as is --margin): one place decides what makes sense.
  plan->add_option("--time", out.timeBudget, "the time budget in seconds (default 10)")
      ->type_name("T")
      ->check(RealInterval::anyNumber());
  plan->add_option("--objective", out.objective, "what the best path is best by (default length)")
      ->type_name("length|smoothness")
      ->check(CLI::IsMember({"length", "smoothness"}).description(""));
  plan->add_option("--seed", out.seed, "the planners' seed (default 0)")
      ->type_name("S")
      ->transform(DecimalInteger());
  plan->add_option_function<std::uint64_t>(
          "--scene-version", [&out](const std::uint64_t& v) { out.sceneVersion = v; },
          "the scene version required (default: any)")
      ->type_name("V")
      ->transform(DecimalInteger());
  plan->add_flag_callback(
      "--no-post-process", [&out] { out.postProcess = false; }, "no post-processing: the planner's own path");
  plan->add_option("--margin", out.clearanceMargin,
                   "robot padding kept by planning and post-processing (default 0)")
      ->type_name("M")
      ->check(RealInterval::anyNumber());
  plan->add_option("--server", out.server, "the server that is to plan it (default: the less loaded)")
      ->type_name("ID")
      ->check(nonEmpty("a server id (see rmpd status)"));
  plan->add_flag("--progress", out.progress,
                 "live progress on stderr: elapsed, instances solved, best length so far");
  plan->add_flag("--json", out.json, "the result as one JSON object");
  plan->add_option("--out", out.outFile, "write the path in OMPL's matrix format")
      ->type_name("FILE.path")
      ->check(nonEmpty("a file name"));

  auto* status = app->add_subcommand("status", "list the servers seen: queue, active requests, scenes");
  status->fallthrough();
  status->footer(std::string(kCommonOptionsNote) + "\n" + kExitNote);
  status->add_flag("--json", out.json, "as one JSON object");

  auto* view = app->add_subcommand(
      "view", "a self-contained 3D page: the scene, each path, the robot animated along the chosen one");
  view->fallthrough();
  view->footer(kExitNote);
  view->add_option("SCENE", out.sceneSpec, "builtin:NAME, FILE.cfg or FILE.pbtxt")->required();
  view->add_option("PATH", out.pathFiles, "path files (OMPL's matrix format)")->required();
  view->add_option("--out", out.outFile, "the page to write")
      ->type_name("FILE.html")
      ->required()
      ->check(nonEmpty("a file name"));
  return app;
}

/** The arguments nobody took, named as the hand-written parser named them. */
std::string extrasMessage(const CLI::App& app, const std::vector<std::string>& extras) {
  const std::string& first = extras.front();
  const bool option = !first.empty() && first[0] == '-';
  if (app.get_subcommands().empty() && !option)
    return "unknown command '" + first + "' (known: " + kKnownCommands + ")";
  if (app.get_subcommand("scene")->parsed() &&
      !app.get_subcommand("scene")->get_subcommand("put")->parsed() && !option)
    return "unknown scene sub-command '" + first + "' (known: put)";
  return (option ? "unknown option '" : "unexpected argument '") + first + "'";
}

}  // namespace

CliArguments parseCliArguments(const std::vector<std::string>& args) {
  CliArguments out;
  StateTexts states;
  const auto app = makeApp(out, states);
  const auto usageError = [&app](const std::string& message) { return UsageError(message, app->help()); };
  cmdline::ParseOutcome outcome{};
  try {
    outcome = cmdline::parseCommandLine(*app, args);
  } catch (const std::invalid_argument& e) {
    throw usageError(e.what());
  }
  if (outcome == cmdline::ParseOutcome::HELP) {
    out.command = CliArguments::Command::HELP;
    out.helpText = app->help();
    return out;
  }
  if (!app->remaining().empty()) throw usageError(extrasMessage(*app, app->remaining()));

  const auto* scene = app->get_subcommand("scene");
  if (scene->parsed()) {
    if (!scene->get_subcommand("put")->parsed()) throw usageError("scene needs a sub-command: scene put ...");
    out.command = CliArguments::Command::SCENE_PUT;
    const bool urdf = std::filesystem::path(out.sceneSpec).extension() == ".urdf";
    if (!urdf && (!out.environmentFiles.empty() || !out.toolLink.empty()))
      throw usageError("scene put: --environment and --tool go with an arm's FILE.urdf");
    if (urdf && (out.environmentFiles.empty() || out.toolLink.empty()))
      throw usageError("scene put FILE.urdf: name the obstacles (--environment MESH) and the tool link (--tool LINK)");
  } else if (app->get_subcommand("plan")->parsed()) {
    out.command = CliArguments::Command::PLAN;
    const bool hasGoal = !states.goal.empty() || !states.goalPose.empty();
    if (!states.goal.empty() && !states.goalPose.empty()) throw usageError("plan: give --goal or --goal-pose, not both");
    if (!states.approachAxis.empty() && states.goalPose.empty())
      throw usageError("plan: --approach-axis goes with --goal-pose");
    if (states.start.empty() != !hasGoal)
      throw usageError(
          "plan: give --start and a goal (--goal or --goal-pose), or neither (then the scene's default query is used)");
    // Checked already (stateValues()): these only convert.
    if (!states.start.empty()) readStateValues(states.start, out.start);
    if (!states.goal.empty()) readStateValues(states.goal, out.goal);
    if (!states.goalPose.empty()) readStateValues(states.goalPose, out.goalPose);
    if (!states.approachAxis.empty()) readStateValues(states.approachAxis, out.approachAxis);
    if (!out.goalPose.empty()) {
      try {
        poseTargetFromValues(out.goalPose, out.approachAxis, 0.0, 0.0, "plan: --goal-pose");
      } catch (const std::invalid_argument& e) {
        throw usageError(e.what());
      }
    }
  } else if (app->get_subcommand("status")->parsed()) {
    out.command = CliArguments::Command::STATUS;
  } else if (app->get_subcommand("view")->parsed()) {
    out.command = CliArguments::Command::VIEW;
  } else {
    throw usageError(std::string("no command given (known: ") + kKnownCommands + ")");
  }
  return out;
}

std::string cliUsage() {
  CliArguments unused;
  StateTexts states;
  return makeApp(unused, states)->help();
}

}  // namespace rmpd
