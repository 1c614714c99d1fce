#pragma once

#include <iosfwd>

#include "client/Client.h"
#include "client/cli/CliArguments.h"

namespace rmpd {

/** The CLI's exit statuses (also in cliUsage()). */
enum CliExit : int {
  CLI_OK = 0,           ///< plan: SOLVED; scene put: a server reports the scene ready; status: a server seen
  CLI_NOT_SOLVED = 1,   ///< plan: the server answered with any other status
  CLI_BAD_INPUT = 2,    ///< the command line or a file it names is wrong
  CLI_UNAVAILABLE = 3,  ///< no server, no acknowledgement or no answer in time, a DDS error
};

/** The client every command uses: --domain, --config and --wait (as the discovery timeout). */
Client::Options clientOptions(const CliArguments& args);

/** One function per command; each prints its result to `out` and its diagnostics to `err`. */
int runScenePut(const CliArguments& args, std::ostream& out, std::ostream& err);
int runPlan(const CliArguments& args, std::ostream& out, std::ostream& err);
int runStatus(const CliArguments& args, std::ostream& out, std::ostream& err);
/** rmpd view: no DDS; the scene and the paths from files. */
int runView(const CliArguments& args, std::ostream& out, std::ostream& err);

/** Parses argv, runs the command and maps every failure to its exit status and one clear line. */
int runCli(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace rmpd
