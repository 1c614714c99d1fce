#pragma once

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace rmpd::test {

/** What a finished command printed and how it ended. */
struct CommandResult {
  int exitCode = -1;  ///< the exit status; -1 when it died of a signal or timed out
  bool timedOut = false;
  std::string out;
  std::string err;
};

/** The whole text of `path` (a child's log, a command's output file); empty when it cannot be read. */
std::string readText(const std::string& path);

/** Runs `argv` (argv[0] a path) with `env` added to this process's environment, and kills it with
 * SIGKILL when it has not ended within `timeoutSeconds`: a hung child fails its test, it does not hang
 * the suite. */
CommandResult runCommand(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                         double timeoutSeconds);

/** A long-running child (the server), its stdout and stderr appended to `logFile`. The destructor
 * stops it (SIGTERM, then SIGKILL after a grace period) so that no test leaves a server behind. */
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
               const std::string& logFile);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  /** SIGTERM, waits up to `graceSeconds`, then SIGKILL; returns the exit status (-1 after a signal). */
  int stop(double graceSeconds = 5.0);
  /** kill -9, as a crash would. */
  void kill9();

 private:
  int reap(bool block);

  pid_t pid_ = -1;
  int status_ = -1;
};

}  // namespace rmpd::test
