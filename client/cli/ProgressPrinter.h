#pragma once

#include <mutex>
#include <ostream>

#include "idl/Messages.h"

namespace rmpd {

/** `rmpd plan --progress`: one progress line per PlanFeedback event — elapsed time, instances solved
 * of N, the best length so far and what just happened. On a terminal the line is rewritten in place;
 * elsewhere (a log, a pipe) each event gets a line of its own. Thread safe: events come on the
 * client's receive thread while the main thread may write too (through write()). */
class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& err, bool rewriteInPlace) : err_(err), inPlace_(rewriteInPlace) {}

  void show(const msg::PlanFeedback& feedback);
  /** Ends the progress line (on a terminal), so that what follows starts on a line of its own. */
  void finish();

 private:
  std::mutex mutex_;
  std::ostream& err_;
  bool inPlace_;
  bool lineOpen_ = false;
  double bestLength_ = -1.0;
};

}  // namespace rmpd
