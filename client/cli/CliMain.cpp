#include <ostream>
#include <string>
#include <vector>

#include "client/cli/CliCommands.h"
#include "idl/DdsError.h"

namespace rmpd {

Client::Options clientOptions(const CliArguments& args) {
  Client::Options options;
  options.domain = args.domain;
  options.configFile = args.configFile;
  options.securityDir = args.securityDir;
  options.discoveryTimeout = args.waitSeconds;
  return options;
}

int runCli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CliArguments args;
  try {
    args = parseCliArguments(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    err << "rmpd: " << e.what() << "\n\n" << (e.usage().empty() ? cliUsage() : e.usage());
    return CLI_BAD_INPUT;
  }
  try {
    switch (args.command) {
      case CliArguments::Command::HELP:
        out << (args.helpText.empty() ? cliUsage() : args.helpText);
        return CLI_OK;
      case CliArguments::Command::SCENE_PUT:
        return runScenePut(args, out, err);
      case CliArguments::Command::PLAN:
        return runPlan(args, out, err);
      case CliArguments::Command::STATUS:
        return runStatus(args, out, err);
      case CliArguments::Command::VIEW:
        return runView(args, out, err);
    }
  } catch (const std::invalid_argument& e) {
    // e.g. a --config file that does not exist, a domain id Cyclone refuses
    err << "rmpd: " << e.what() << '\n';
    return CLI_BAD_INPUT;
  } catch (const dds::DdsError& e) {
    err << "rmpd: DDS: " << e.what() << '\n';
    return CLI_UNAVAILABLE;
  } catch (const std::exception& e) {
    err << "rmpd: " << e.what() << '\n';
    return CLI_UNAVAILABLE;
  }
  return CLI_BAD_INPUT;
}

}  // namespace rmpd
