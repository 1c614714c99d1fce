#include "common/cmdline/CommandLine.h"

#include <CLI/Error.hpp>
#include <stdexcept>

namespace rmpd::cmdline {

void useProjectDefaults(CLI::App& app) {
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

ParseOutcome parseCommandLine(CLI::App& app, const std::vector<std::string>& args) {
  // CLI11 takes a vector of arguments last first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return ParseOutcome::HELP;
  } catch (const CLI::ParseError& e) {
    throw std::invalid_argument(e.what());
  }
  return ParseOutcome::RUN;
}

ParseOutcome parseCommandLine(CLI::App& app, int argc, const char* const* argv) {
  return parseCommandLine(app, std::vector<std::string>(argv + (argc > 0 ? 1 : 0), argv + argc));
}

}  // namespace rmpd::cmdline
