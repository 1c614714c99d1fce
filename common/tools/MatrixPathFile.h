#pragma once

#include <string>
#include <vector>

namespace rmpd {

/** Paths in OMPL's matrix format (PathGeometric::printAsMatrix, OMPL.app's .path files): one state a
 * line, its reals separated by spaces. Written at full precision, unlike printAsMatrix's default
 * six digits, so that a path read back is the path that was checked. */
void writeMatrixPath(const std::string& file, const std::vector<std::vector<double>>& path);

/** Blank lines are skipped. Throws std::runtime_error naming the file on an unreadable file, and on
 * a line that is not all numbers or differs in length from the first (with its line number). */
std::vector<std::vector<double>> readMatrixPath(const std::string& file);

}  // namespace rmpd
