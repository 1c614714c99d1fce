#include "tests/integration/Subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rmpd::test {

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {

using Clock = std::chrono::steady_clock;

/** argv and the environment as exec wants them, built before fork(): the test process runs DDS
 * threads, so the child may call only async-signal-safe functions (no malloc, no setenv) until exec. */
class ExecImage {
 public:
  ExecImage(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env)
      : argv_(argv) {
    for (char** e = environ; *e != nullptr; ++e) {
      const std::string entry = *e;
      const std::string name = entry.substr(0, entry.find('='));
      if (env.count(name) == 0) env_.push_back(entry);
    }
    for (const auto& [name, value] : env) env_.push_back(name + "=" + value);
    for (auto& a : argv_) argp_.push_back(a.data());
    argp_.push_back(nullptr);
    for (auto& e : env_) envp_.push_back(e.data());
    envp_.push_back(nullptr);
  }

  [[noreturn]] void exec() const {
    execve(argp_[0], argp_.data(), envp_.data());
    const char message[] = "exec failed\n";
    [[maybe_unused]] auto ignored = write(2, message, sizeof message - 1);
    _exit(127);
  }

 private:
  std::vector<std::string> argv_;
  std::vector<std::string> env_;
  std::vector<char*> argp_;
  std::vector<char*> envp_;
};

int decodeStatus(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

CommandResult runCommand(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
                         double timeoutSeconds) {
  if (argv.empty()) throw std::invalid_argument("runCommand: empty argv");
  const ExecImage image(argv, env);
  int outPipe[2];
  int errPipe[2];
  if (pipe2(outPipe, O_CLOEXEC) != 0 || pipe2(errPipe, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    dup2(outPipe[1], 1);
    dup2(errPipe[1], 2);
    image.exec();
  }
  close(outPipe[1]);
  close(errPipe[1]);

  CommandResult result;
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
  pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open = 2;
  while (open > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      result.timedOut = true;
      kill(pid, SIGKILL);
      break;
    }
    if (poll(fds, 2, static_cast<int>(left)) < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<std::size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  for (auto& fd : fds)
    if (fd.fd >= 0) close(fd.fd);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exitCode = result.timedOut ? -1 : decodeStatus(status);
  return result;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::map<std::string, std::string>& env, const std::string& logFile) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  const ExecImage image(argv, env);
  const int log = open(logFile.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open log '" + logFile + "': " + std::strerror(errno));
  pid_ = fork();
  if (pid_ < 0) {
    close(log);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    dup2(log, 1);
    dup2(log, 2);
    image.exec();
  }
  close(log);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0) stop(2.0);
}

int ChildProcess::reap(bool block) {
  if (pid_ <= 0) return 1;
  int status = 0;
  pid_t r;
  do {
    r = waitpid(pid_, &status, block ? 0 : WNOHANG);
  } while (r < 0 && errno == EINTR);
  if (r == pid_) {
    status_ = decodeStatus(status);
    pid_ = -1;
    return 1;
  }
  return 0;
}

bool ChildProcess::running() {
  return pid_ > 0 && reap(false) == 0;
}

int ChildProcess::stop(double graceSeconds) {
  if (pid_ <= 0) return status_;
  kill(pid_, SIGTERM);
  const auto deadline = Clock::now() + std::chrono::duration<double>(graceSeconds);
  while (Clock::now() < deadline) {
    if (reap(false)) return status_;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid_, SIGKILL);
  reap(true);
  status_ = -1;
  return status_;
}

void ChildProcess::kill9() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  reap(true);
  status_ = -1;
}

}  // namespace rmpd::test
