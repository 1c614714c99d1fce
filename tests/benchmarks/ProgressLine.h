#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace rmpd::bench {

/** The progress line on stderr: planner, run i/R, elapsed time and that planner's runs solved so far.
 *
 * On a terminal one line is redrawn in place, also during a run (a ticker thread redraws it every
 * half second, so a 60 s run is not silent); otherwise (nohup, CI logs) one plain line is appended
 * per finished run. The ticker only prints: planners never share a thread with it. */
class ProgressLine {
 public:
  /** `runs` per planner. */
  ProgressLine(bool enabled, unsigned runs);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  void beginRun(const std::string& planner, unsigned runIndex);
  /** Ends the run; `note` (an unsolved run's status, or what a solved run had to do) is printed after
   * the run's line. */
  void endRun(bool solved, const std::string& note = {});
  /** After the last run. */
  void finish();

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
  struct Tally {
    unsigned done = 0;
    unsigned solved = 0;
  };
  unsigned runs_;
  std::map<std::string, Tally> tallies_;
  std::string planner_;
  unsigned run_ = 0;
  double lastRun_ = 0.0;  ///< seconds the last finished run took
  Clock::time_point start_ = Clock::now();
  Clock::time_point runStart_;
  std::thread ticker_;
};

}  // namespace rmpd::bench
