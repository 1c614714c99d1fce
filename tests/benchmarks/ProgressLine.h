#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace rmpd::bench {

/** The progress line on stderr: planner, run i/R, elapsed time and runs solved so far.
 *
 * On a terminal one line is redrawn in place, also during a run (a ticker thread redraws it every
 * half second, so a 60 s run is not silent); otherwise (nohup, CI logs) one plain line is appended
 * per finished run. The ticker only prints: planners never share a thread with it. */
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void beginPlanner(const std::string& planner, unsigned runs);
  void beginRun(unsigned runIndex);
  void endRun(bool solved);
  void endPlanner();

 private:
  using Clock = std::chrono::steady_clock;
  std::string text() const;  // with mutex_ held
  void draw();               // with mutex_ held
  void tick();

  bool enabled_;
  bool terminal_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool active_ = false;
  std::string planner_;
  unsigned runs_ = 0;
  unsigned run_ = 0;
  unsigned solved_ = 0;
  unsigned done_ = 0;
  double lastRun_ = 0.0;  ///< seconds the last finished run took
  Clock::time_point plannerStart_;
  Clock::time_point runStart_;
  std::thread ticker_;
};

}  // namespace rmpd::bench
