#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace rmpd::test {

/** A real rmpd-server process for loopback tests: started with the given arguments, stopped by
 * SIGTERM (or SIGKILL) and reaped. Its output goes to `logFile`. */
class ServerProcess {
 public:
  ServerProcess(const std::string& binary, const std::vector<std::string>& arguments, const std::string& logFile);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  /** Sends `signal` and waits for the exit; returns the exit status (128 + signal when killed). */
  int stop(int signal);
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
};

}  // namespace rmpd::test
