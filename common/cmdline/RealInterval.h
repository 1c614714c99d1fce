#pragma once

#include <CLI/CLI.hpp>  // CLI11 2.1's part headers do not stand alone
#include <limits>
#include <optional>
#include <string>

namespace rmpd::cmdline {

/** A real option's value: a number as CLI11 converts it (strtold: "2.5", "1e-3", "inf", "nan"),
 * optionally finite and within an interval. A check: CLI11 then converts the same text.
 *
 * Why not CLI::Range or CLI::PositiveNumber: in CLI11 2.1 both let NaN through and print their
 * bounds with std::to_string, so PositiveNumber's message ends in a 309-digit upper bound and
 * Range(0.0, 3600.0) reads "not in range 0.000000 to 3600.000000"; neither has an open end. */
class RealInterval : public CLI::Validator {
 public:
  /** Any number, NaN and infinities included: for values another component judges (the server
   * judges rmpd plan's --time and --margin, so the CLI shows the server's own message). */
  static RealInterval anyNumber();
  /** Finite, in (0, max]. */
  static RealInterval positive(double max = std::numeric_limits<double>::infinity());
  /** Finite, in [min, max]. */
  static RealInterval closed(double min, double max = std::numeric_limits<double>::infinity());

  /** `text` as the number CLI11 will make of it; nothing when it is not a number. */
  static std::optional<double> read(const std::string& text);

 private:
  RealInterval(bool finite, double min, bool minOpen, double max);
};

}  // namespace rmpd::cmdline
