#include "client/cli/ProgressPrinter.h"

#include <iomanip>
#include <sstream>

namespace rmpd {

void ProgressPrinter::show(const msg::PlanFeedback& f) {
  const std::lock_guard lock(mutex_);
  if (!f.path.empty()) bestLength_ = f.length;
  std::ostringstream line;
  line << std::fixed << std::setprecision(2) << "rmpd: " << f.elapsed << " s, instances solved " << f.instancesSolved
       << '/' << f.instances << ", best length ";
  if (bestLength_ >= 0.0)
    line << std::setprecision(4) << bestLength_;
  else
    line << '-';
  line << " | instance " << f.instance << ": " << msg::toString(f.event);
  if (!f.stage.empty()) line << " (" << f.stage << ')';
  if (!f.message.empty()) line << ": " << f.message;
  if (inPlace_) {
    err_ << '\r' << line.str() << "\x1b[K" << std::flush;  // the rest of the old line erased
    lineOpen_ = true;
  } else {
    err_ << line.str() << '\n' << std::flush;
  }
}

void ProgressPrinter::finish() {
  const std::lock_guard lock(mutex_);
  if (lineOpen_) err_ << '\n' << std::flush;
  lineOpen_ = false;
}

}  // namespace rmpd
