#include "client/cli/CliArguments.h"

#include <charconv>
#include <cstdlib>
#include <limits>

namespace rmpd {

namespace {

std::uint64_t parseUnsigned(const std::string& text, const std::string& option) {
  std::uint64_t v = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
    throw UsageError(option + " expects a non-negative integer, got '" + text + "'");
  return v;
}

double parseDouble(const std::string& text, const std::string& option) {
  // strtod rather than from_chars: it also reads "nan", "inf" and "1e-3" the way users type them.
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw UsageError(option + " expects a number, got '" + text + "'");
  return v;
}

/** Walks the arguments; every option's value is taken with value(). */
class ArgumentCursor {
 public:
  explicit ArgumentCursor(const std::vector<std::string>& args) : args_(args) {}
  bool done() const { return i_ >= args_.size(); }
  const std::string& next() { return args_[i_++]; }
  const std::string& value(const std::string& option) {
    if (done()) throw UsageError(option + " needs a value");
    return next();
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t i_ = 0;
};

/** Options every command takes; false when `option` is none of them. */
bool parseCommonOption(const std::string& option, ArgumentCursor& cursor, CliArguments& out) {
  if (option == "--domain") {
    const auto domain = parseUnsigned(cursor.value(option), option);
    // The RTPS port mapping leaves room for domain ids 0..232 only.
    if (domain > 232) throw UsageError("--domain must be between 0 and 232, got " + std::to_string(domain));
    out.domain = static_cast<int>(domain);
    return true;
  }
  if (option == "--config") {
    out.configFile = cursor.value(option);
    if (out.configFile.empty()) throw UsageError("--config needs a Cyclone XML file");
    return true;
  }
  if (option == "--security") {
    out.securityDir = cursor.value(option);
    if (out.securityDir.empty()) throw UsageError("--security needs an identity directory");
    return true;
  }
  if (option == "--wait") {
    out.waitSeconds = parseDouble(cursor.value(option), option);
    if (!(out.waitSeconds > 0.0) || out.waitSeconds > 3600.0)
      throw UsageError("--wait expects seconds in (0, 3600]");
    return true;
  }
  if (option == "--help" || option == "-h") {
    out.command = CliArguments::Command::HELP;
    return true;
  }
  return false;
}

void parseScenePut(ArgumentCursor& cursor, CliArguments& out) {
  while (!cursor.done()) {
    const std::string arg = cursor.next();
    if (parseCommonOption(arg, cursor, out)) continue;
    if (arg == "--name") {
      out.sceneName = cursor.value(arg);
      if (out.sceneName.empty()) throw UsageError("--name must not be empty");
    } else if (arg == "--version") {
      out.sceneVersion = parseUnsigned(cursor.value(arg), arg);
      if (*out.sceneVersion == 0) throw UsageError("--version must be positive (0 means 'any' on the wire)");
    } else if (arg.rfind("--", 0) == 0) {
      throw UsageError("scene put: unknown option '" + arg + "'");
    } else if (out.sceneSpec.empty()) {
      out.sceneSpec = arg;
    } else {
      throw UsageError("scene put takes one scene (got '" + out.sceneSpec + "' and '" + arg + "')");
    }
  }
  if (out.sceneSpec.empty() && out.command != CliArguments::Command::HELP)
    throw UsageError("scene put needs a scene: FILE.cfg, FILE.pbtxt or builtin:NAME");
}

void parsePlan(ArgumentCursor& cursor, CliArguments& out) {
  while (!cursor.done()) {
    const std::string arg = cursor.next();
    if (parseCommonOption(arg, cursor, out)) continue;
    if (arg == "--scene") {
      out.scene = cursor.value(arg);
    } else if (arg == "--start") {
      out.start = parseStateValues(cursor.value(arg), arg);
    } else if (arg == "--goal") {
      out.goal = parseStateValues(cursor.value(arg), arg);
    } else if (arg == "--planner") {
      out.planner = cursor.value(arg);
    } else if (arg == "--instances") {
      const auto k = parseUnsigned(cursor.value(arg), arg);
      if (k > std::numeric_limits<unsigned>::max()) throw UsageError("--instances is too large");
      out.instances = static_cast<unsigned>(k);
    } else if (arg == "--time") {
      out.timeBudget = parseDouble(cursor.value(arg), arg);
    } else if (arg == "--objective") {
      out.objective = cursor.value(arg);
      if (out.objective != "length" && out.objective != "smoothness")
        throw UsageError("--objective expects length or smoothness, got '" + out.objective + "'");
    } else if (arg == "--seed") {
      out.seed = parseUnsigned(cursor.value(arg), arg);
    } else if (arg == "--scene-version") {
      out.sceneVersion = parseUnsigned(cursor.value(arg), arg);
    } else if (arg == "--no-post-process") {
      out.postProcess = false;
    } else if (arg == "--margin") {
      out.clearanceMargin = parseDouble(cursor.value(arg), arg);
    } else if (arg == "--server") {
      out.server = cursor.value(arg);
      if (out.server.empty()) throw UsageError("--server needs a server id (see rmpd status)");
    } else if (arg == "--progress") {
      out.progress = true;
    } else if (arg == "--json") {
      out.json = true;
    } else if (arg == "--out") {
      out.outFile = cursor.value(arg);
      if (out.outFile.empty()) throw UsageError("--out needs a file name");
    } else {
      throw UsageError("plan: unknown argument '" + arg + "'");
    }
  }
  if (out.scene.empty() && out.command != CliArguments::Command::HELP)
    throw UsageError("plan needs --scene NAME");
  if (out.start.empty() != out.goal.empty() && out.command != CliArguments::Command::HELP)
    throw UsageError(
        "plan: give both --start and --goal, or neither (then the scene's default query is used)");
}

void parseStatus(ArgumentCursor& cursor, CliArguments& out) {
  while (!cursor.done()) {
    const std::string arg = cursor.next();
    if (parseCommonOption(arg, cursor, out)) continue;
    if (arg == "--json") {
      out.json = true;
    } else {
      throw UsageError("status: unknown argument '" + arg + "'");
    }
  }
}

void parseView(ArgumentCursor& cursor, CliArguments& out) {
  while (!cursor.done()) {
    const std::string arg = cursor.next();
    if (parseCommonOption(arg, cursor, out)) continue;
    if (arg == "--out") {
      out.outFile = cursor.value(arg);
      if (out.outFile.empty()) throw UsageError("--out needs a file name");
    } else if (!arg.empty() && arg[0] == '-') {
      throw UsageError("view: unknown argument '" + arg + "'");
    } else if (out.sceneSpec.empty()) {
      out.sceneSpec = arg;
    } else {
      out.pathFiles.push_back(arg);
    }
  }
  if (out.sceneSpec.empty()) throw UsageError("view needs a scene: builtin:NAME, FILE.cfg or FILE.pbtxt");
  if (out.pathFiles.empty()) throw UsageError("view needs at least one path file (OMPL's matrix format)");
  if (out.outFile.empty()) throw UsageError("view needs --out FILE.html");
}

}  // namespace

std::vector<double> parseStateValues(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto begin = text.find_first_not_of(" \t,", i);
    if (begin == std::string::npos) break;
    const auto end = text.find_first_of(" \t,", begin);
    const std::string field = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    values.push_back(parseDouble(field, option));
    i = end == std::string::npos ? text.size() : end;
  }
  if (values.empty()) throw UsageError(option + " expects the state's values, e.g. \"1 2 0\"");
  return values;
}

CliArguments parseCliArguments(const std::vector<std::string>& args) {
  CliArguments out;
  ArgumentCursor cursor(args);
  while (!cursor.done()) {
    const std::string arg = cursor.next();
    if (arg == "--help" || arg == "-h") return out;  // command stays HELP
    if (parseCommonOption(arg, cursor, out)) continue;
    if (arg == "scene") {
      if (cursor.done()) throw UsageError("scene needs a sub-command: scene put ...");
      const std::string sub = cursor.next();
      if (sub != "put") throw UsageError("unknown scene sub-command '" + sub + "' (known: put)");
      out.command = CliArguments::Command::SCENE_PUT;
      parseScenePut(cursor, out);
      return out;
    }
    if (arg == "plan") {
      out.command = CliArguments::Command::PLAN;
      parsePlan(cursor, out);
      return out;
    }
    if (arg == "view") {
      out.command = CliArguments::Command::VIEW;
      parseView(cursor, out);
      return out;
    }
    if (arg == "status") {
      out.command = CliArguments::Command::STATUS;
      parseStatus(cursor, out);
      return out;
    }
    throw UsageError("unknown command '" + arg + "' (known: scene put, plan, status, view)");
  }
  throw UsageError("no command given (known: scene put, plan, status, view)");
}

std::string cliUsage() {
  return R"(usage:
  rmpd --domain N scene put (FILE.cfg | FILE.pbtxt | builtin:NAME) [--name NAME] [--version V]
  rmpd --domain N plan --scene NAME [--start "v1 v2 ..."] [--goal "..."] [--planner NAME]
       [--instances K] [--time T] [--objective length|smoothness] [--seed S] [--json]
       [--out FILE.path] [--scene-version V] [--no-post-process] [--margin M] [--server ID]
       [--progress]   (live progress on stderr: elapsed, instances solved, best length so far)
  rmpd --domain N status [--json]
  rmpd view (builtin:NAME | FILE.cfg | FILE.pbtxt) PATH [PATH...] --out FILE.html
       (a self-contained 3D page: the scene, each path, the robot animated along the chosen one)
common options: --domain N (DDS domain, default 0), --wait S (seconds to wait for a server, default 10),
                --config FILE (a Cyclone XML, e.g. deploy/cyclonedds-lan.xml; default: CYCLONEDDS_URI),
                --security DIR (DDS Security as the identity in DIR, e.g. PKI/client-1: see
                deploy/security/make-pki.sh; the client id is then the identity's name)
states are in OMPL's matrix format: R2 "x y", SE2 "x y yaw", SE3 "x y z qx qy qz qw".
exit status: 0 solved / scene ready / a server seen; 1 the server answered with another status;
             2 the command line or a file it names is wrong (usage, unreadable or rejected scene,
             unwritable --out); 3 no server, no acknowledgement or answer in time, a DDS failure.
)";
}

}  // namespace rmpd
