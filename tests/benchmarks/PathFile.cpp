#include "tests/benchmarks/PathFile.h"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rmpd::bench {

void writePathFile(const std::string& file, const std::vector<std::vector<double>>& path) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open '" + file + "' for writing");
  char buffer[64];
  for (const auto& state : path) {
    for (std::size_t i = 0; i < state.size(); ++i) {
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, state[i]);
      if (i > 0) out << ' ';
      out.write(buffer, result.ptr - buffer);
    }
    out << '\n';
  }
  out.close();
  if (!out) throw std::runtime_error("error writing '" + file + "'");
}

std::vector<std::vector<double>> readPathFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open path file '" + file + "'");
  std::vector<std::vector<double>> path;
  std::string line;
  for (std::size_t lineNumber = 1; std::getline(in, line); ++lineNumber) {
    std::istringstream tokens(line);
    std::vector<double> state;
    std::string token;
    while (tokens >> token) {
      double value = 0.0;
      const char* last = token.data() + token.size();
      const auto result = std::from_chars(token.data(), last, value);
      if (result.ec != std::errc() || result.ptr != last)
        throw std::runtime_error(file + ":" + std::to_string(lineNumber) + ": '" + token + "' is not a number");
      state.push_back(value);
    }
    if (state.empty()) continue;
    if (!path.empty() && state.size() != path.front().size())
      throw std::runtime_error(file + ":" + std::to_string(lineNumber) + ": " + std::to_string(state.size()) +
                               " values, the first state has " + std::to_string(path.front().size()));
    path.push_back(std::move(state));
  }
  return path;
}

}  // namespace rmpd::bench
