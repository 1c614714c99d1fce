#pragma once

// The CLI's --json output as the tests read it: nlohmann-json, whose parser is strict (it throws
// nlohmann::json::parse_error, with the offset, on malformed or trailing text).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rmpd::test {

using Json = nlohmann::json;

inline Json parseJson(const std::string& text) { return Json::parse(text); }

/** An object's keys, sorted. */
inline std::vector<std::string> keysOf(const Json& object) {
  std::vector<std::string> keys;
  for (const auto& member : object.items()) keys.push_back(member.key());
  return keys;
}

}  // namespace rmpd::test
