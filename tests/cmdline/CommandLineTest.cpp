// common/cmdline: what CLI11 2.1 alone gets wrong for this project, and the error mapping.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/cmdline/CommandLine.h"
#include "common/cmdline/DecimalInteger.h"
#include "common/cmdline/RealInterval.h"

namespace {

using rmpd::cmdline::DecimalInteger;
using rmpd::cmdline::parseCommandLine;
using rmpd::cmdline::ParseOutcome;
using rmpd::cmdline::RealInterval;

std::string errorOf(CLI::App& app, const std::vector<std::string>& args) {
  try {
    parseCommandLine(app, args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DecimalInteger, ReadsDecimalDigitsOnly) {
  CLI::App app;
  rmpd::cmdline::useProjectDefaults(app);
  std::uint64_t n = 0;
  app.add_option("--n", n)->transform(DecimalInteger());
  EXPECT_EQ(parseCommandLine(app, {"--n", "010"}), ParseOutcome::RUN);
  EXPECT_EQ(n, 10u) << "CLI11 alone reads 010 as octal";
  EXPECT_EQ(parseCommandLine(app, {"--n", "18446744073709551615"}), ParseOutcome::RUN);
  EXPECT_EQ(n, UINT64_MAX);
  for (const char* bad : {"-1", "0x10", " 5", "+5", "1e3", "18446744073709551616", ""})
    EXPECT_EQ(errorOf(app, {"--n", bad}),
              std::string("--n: expects a non-negative integer, got '") + bad + "'")
        << bad;
}

TEST(DecimalInteger, RunsBeforeCli11sRange) {
  CLI::App app;
  unsigned n = 0;
  app.add_option("--n", n)->transform(DecimalInteger())->check(CLI::Range(1u, 256u));
  EXPECT_EQ(errorOf(app, {"--n", "0257"}), "--n: Value 257 not in range 1 to 256");
}

TEST(RealInterval, ChecksFinitenessAndBounds) {
  CLI::App app;
  rmpd::cmdline::useProjectDefaults(app);
  double any = 0.0, positive = 0.0, fraction = 0.0;
  app.add_option("--any", any)->check(RealInterval::anyNumber());
  app.add_option("--positive", positive)->check(RealInterval::positive(3600.0));
  app.add_option("--fraction", fraction)->check(RealInterval::closed(0.0, 1.0));
  EXPECT_EQ(parseCommandLine(app, {"--any", "nan", "--positive", "1e-3", "--fraction", "1"}),
            ParseOutcome::RUN);
  EXPECT_TRUE(std::isnan(any));
  EXPECT_DOUBLE_EQ(positive, 1e-3);
  EXPECT_DOUBLE_EQ(fraction, 1.0);
  EXPECT_EQ(errorOf(app, {"--any", "soon"}), "--any: expects a number, got 'soon'");
  EXPECT_EQ(errorOf(app, {"--positive", "0"}), "--positive: expects a finite number in (0, 3600], got '0'");
  EXPECT_EQ(errorOf(app, {"--positive", "nan"}),
            "--positive: expects a finite number in (0, 3600], got 'nan'");
  EXPECT_EQ(errorOf(app, {"--fraction", "-0"}), "");  // -0 is in [0, 1]
  EXPECT_EQ(errorOf(app, {"--fraction", "1.5"}), "--fraction: expects a finite number in [0, 1], got '1.5'");
  EXPECT_EQ(RealInterval::read("2.5"), 2.5);
  EXPECT_FALSE(RealInterval::read("2.5s").has_value());
}

TEST(CommandLine, MapsHelpAndErrors) {
  CLI::App app;
  rmpd::cmdline::useProjectDefaults(app);
  int n = 0;
  app.add_option("--n", n)->required();
  EXPECT_EQ(parseCommandLine(app, {"--help"}), ParseOutcome::HELP);
  EXPECT_EQ(errorOf(app, {}), "--n is required");
  EXPECT_EQ(errorOf(app, {"--n", "1", "--m"}), "The following argument was not expected: --m");
  EXPECT_EQ(parseCommandLine(app, {"--n", "1", "--n", "2"}), ParseOutcome::RUN);
  EXPECT_EQ(n, 2) << "a repeated option's last value wins";
}

}  // namespace
