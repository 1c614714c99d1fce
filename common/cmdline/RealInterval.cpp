#include "common/cmdline/RealInterval.h"

#include <cmath>
#include <sstream>

namespace rmpd::cmdline {

namespace {

/** Bounds as a user types them: 3600, 0.5, 1e+06 (not std::to_string's 3600.000000). */
std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/** "> 0", ">= 0", "in (0, 3600]", "in [0, 1]". */
std::string intervalText(double min, bool minOpen, double max) {
  if (std::isinf(max)) return (minOpen ? "> " : ">= ") + shortNumber(min);
  return std::string("in ") + (minOpen ? "(" : "[") + shortNumber(min) + ", " + shortNumber(max) + "]";
}

}  // namespace

std::optional<double> RealInterval::read(const std::string& text) {
  // The conversion CLI11 applies to a double option (its detail namespace: CLI11 2.1 has no public
  // reader), so that a value this accepts converts, and rmpd plan's states read numbers the same way.
  double value = 0.0;
  if (!CLI::detail::lexical_cast(text, value)) return std::nullopt;
  return value;
}

RealInterval RealInterval::anyNumber() {
  return RealInterval(false, -std::numeric_limits<double>::infinity(), false,
                      std::numeric_limits<double>::infinity());
}

RealInterval RealInterval::positive(double max) {
  return RealInterval(true, 0.0, true, max);
}

RealInterval RealInterval::closed(double min, double max) {
  return RealInterval(true, min, false, max);
}

RealInterval::RealInterval(bool finite, double min, bool minOpen, double max) : CLI::Validator("") {
  const std::string interval = finite ? intervalText(min, minOpen, max) : "";
  // No description: it would follow the option's type in --help; each option's help states its range.
  func_ = [finite, min, minOpen, max, interval](std::string& text) -> std::string {
    const auto value = read(text);
    if (!value) return "expects a number, got '" + text + "'";
    if (!finite) return {};
    const bool inside = std::isfinite(*value) && (minOpen ? *value > min : *value >= min) && *value <= max;
    if (!inside) return "expects a finite number " + interval + ", got '" + text + "'";
    return {};
  };
}

}  // namespace rmpd::cmdline
