#include "tests/benchmarks/ProgressLine.h"

#include <unistd.h>

#include <cstdio>

namespace rmpd::bench {

namespace {

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

ProgressLine::ProgressLine(bool enabled, unsigned runs)
    : enabled_(enabled), terminal_(enabled && isatty(fileno(stderr)) == 1), runs_(runs) {
  if (terminal_) ticker_ = std::thread([this] { tick(); });
}

ProgressLine::~ProgressLine() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void ProgressLine::beginRun(const std::string& planner, unsigned runIndex) {
  std::lock_guard<std::mutex> lock(mutex_);
  planner_ = planner;
  run_ = runIndex + 1;
  runStart_ = Clock::now();
  active_ = true;
  draw();
}

void ProgressLine::endRun(bool solved, const std::string& note) {
  std::lock_guard<std::mutex> lock(mutex_);
  Tally& tally = tallies_[planner_];
  ++tally.done;
  if (solved) ++tally.solved;
  active_ = false;
  lastRun_ = seconds(Clock::now() - runStart_);
  if (!enabled_) return;
  if (terminal_) {
    draw();
  } else {
    std::fprintf(stderr, "[rmpd-bench] %s  run %u/%u  %s in %.3f s  elapsed %.1f s  solved %u/%u%s%s\n",
                 planner_.c_str(), run_, runs_, solved ? "solved" : "failed", lastRun_,
                 seconds(Clock::now() - start_), tally.solved, tally.done, note.empty() ? "" : ": ",
                 note.c_str());
  }
}

void ProgressLine::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (enabled_ && terminal_) std::fputc('\n', stderr);
}

std::string ProgressLine::text() const {
  const auto found = tallies_.find(planner_);
  const Tally tally = found == tallies_.end() ? Tally{} : found->second;
  char buffer[256];
  const auto now = Clock::now();
  std::snprintf(buffer, sizeof buffer, "[rmpd-bench] %s  run %u/%u  %s %.1f s  elapsed %.1f s  solved %u/%u",
                planner_.c_str(), run_, runs_, active_ ? "running" : "last", active_ ? seconds(now - runStart_) : lastRun_,
                seconds(now - start_), tally.solved, tally.done);
  return buffer;
}

void ProgressLine::draw() {
  if (!enabled_ || !terminal_) return;
  std::fprintf(stderr, "\r\033[K%s", text().c_str());
  std::fflush(stderr);
}

void ProgressLine::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(500));
    if (!stop_ && active_) draw();
  }
}

}  // namespace rmpd::bench
