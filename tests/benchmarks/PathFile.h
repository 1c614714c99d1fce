#pragma once

#include <string>
#include <vector>

namespace rmpd::bench {

/** A path in OMPL's matrix format, the format of OMPL.app's .path files: one state a line, its reals
 * separated by spaces (SE(3): x y z qx qy qz qw). Written with round-trip precision. Throws
 * std::runtime_error naming the file when it cannot be written. */
void writePathFile(const std::string& file, const std::vector<std::vector<double>>& path);

/** Reads such a file back; throws std::runtime_error naming the file and line on an unreadable file,
 * a non-number, or lines of different lengths. Empty lines are skipped. */
std::vector<std::vector<double>> readPathFile(const std::string& file);

}  // namespace rmpd::bench
