#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rmpd::test {

/** Calls `parse(argc, argv)` as a tool's main() does, with `program` as argv[0] before `args`. */
template <class Parse>
auto parseCommandLine(Parse parse, const char* program, std::vector<const char*> args) {
  args.insert(args.begin(), program);
  return parse(static_cast<int>(args.size()), args.data());
}

/** The message of the std::invalid_argument that parsing `args` throws (the tools' usage errors);
 * empty when it throws none. */
template <class Parse>
std::string commandLineError(Parse parse, const char* program, std::vector<const char*> args) {
  try {
    parseCommandLine(parse, program, std::move(args));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace rmpd::test
