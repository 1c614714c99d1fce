#pragma once

#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace rmpd::test {

/** A parsed JSON document, for checking the CLI's --json output exactly (key set, types). Strict:
 * parseJson throws std::runtime_error with the offset of the first error and on trailing text. */
struct JsonValue {
  using Array = std::vector<JsonValue>;
  using Object = std::map<std::string, JsonValue>;
  enum class Kind { NUL, BOOL, INTEGER, REAL, STRING, ARRAY, OBJECT };

  Kind kind = Kind::NUL;
  bool boolean = false;
  double number = 0.0;  ///< INTEGER and REAL
  std::string text;
  std::shared_ptr<Array> array;
  std::shared_ptr<Object> object;

  bool isNumber() const { return kind == Kind::INTEGER || kind == Kind::REAL; }
  const JsonValue& at(const std::string& key) const;  ///< throws when not an object or key absent
  std::vector<std::string> keys() const;
};

JsonValue parseJson(const std::string& text);

}  // namespace rmpd::test
