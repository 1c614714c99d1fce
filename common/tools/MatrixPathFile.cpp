#include "common/tools/MatrixPathFile.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rmpd {

void writeMatrixPath(const std::string& file, const std::vector<std::vector<double>>& path) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write path file '" + file + "': " + std::strerror(errno));
  for (const auto& state : path) {
    std::string line;
    for (std::size_t i = 0; i < state.size(); ++i) {
      char buffer[64];
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, state[i]);
      if (i > 0) line += ' ';
      line.append(buffer, result.ptr);
    }
    out << line << '\n';
  }
  out.flush();
  if (!out) throw std::runtime_error("writing path file '" + file + "' failed");
}

std::vector<std::vector<double>> readMatrixPath(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read path file '" + file + "': " + std::strerror(errno));
  std::vector<std::vector<double>> path;
  std::string line;
  for (int lineNumber = 1; std::getline(in, line); ++lineNumber) {
    std::istringstream fields(line);
    std::vector<double> state;
    std::string field;
    while (fields >> field) {
      double v = 0.0;
      const auto result = std::from_chars(field.data(), field.data() + field.size(), v);
      if (result.ec != std::errc() || result.ptr != field.data() + field.size())
        throw std::runtime_error(file + ":" + std::to_string(lineNumber) + ": '" + field +
                                 "' is not a number");
      state.push_back(v);
    }
    if (state.empty()) continue;
    if (!path.empty() && state.size() != path.front().size())
      throw std::runtime_error(file + ":" + std::to_string(lineNumber) + ": " + std::to_string(state.size()) +
                               " values where the first state has " + std::to_string(path.front().size()));
    path.push_back(std::move(state));
  }
  return path;
}

}  // namespace rmpd
