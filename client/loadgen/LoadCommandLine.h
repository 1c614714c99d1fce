#pragma once

#include <string>
#include <vector>

#include "client/loadgen/LoadGenerator.h"

namespace rmpd {

/** rmpd-loadgen's command line (main.cpp). */
struct LoadCommandLine {
  LoadOptions options;
  std::vector<std::string> skip;  ///< phases not run: overhead, throughput, integrity
  bool help = false;
};

/** Parses argv. Throws std::invalid_argument naming the bad option and value; `--help` sets help. */
LoadCommandLine parseLoadCommandLine(int argc, const char* const* argv);

/** The help CLI11 writes from the options (--help, and after a bad command line). */
std::string loadgenUsage();

}  // namespace rmpd
