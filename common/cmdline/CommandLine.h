#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace rmpd::cmdline {

/** What parsing asked for: run the tool, or print app.help() (the help of the subcommand asked
 * about, if any) on stdout and exit 0. */
enum class ParseOutcome { RUN, HELP };

/** The settings every tool's CLI::App gets before its options are added: a repeated option's last
 * value wins, as it did with the hand-written parsers (CLI11 refuses a repeat by default). */
void useProjectDefaults(CLI::App& app);

/** Parses `args` (the program name excluded) with `app`. Throws std::invalid_argument with CLI11's
 * message (it names the option and the value) for any parse error: CLI11's own exit codes (100 and
 * up) are not used, each tool keeps the exit status it documents for a bad command line. */
ParseOutcome parseCommandLine(CLI::App& app, const std::vector<std::string>& args);
ParseOutcome parseCommandLine(CLI::App& app, int argc, const char* const* argv);

}  // namespace rmpd::cmdline
