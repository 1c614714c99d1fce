#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace rmpd::bench {

/** A JSON value small enough to keep the benchmark free of extra dependencies.
 *
 * Integers and reals are kept apart on purpose: the report's schema distinguishes `int` from `float`,
 * and readers such as Python's json module type "30" as int and "30.0" as float. So reals are always
 * written with a decimal point or an exponent, and non-finite reals are written as null. Objects keep
 * their insertion order, so the report reads in the order the schema lists its keys. */
class JsonValue {
 public:
  enum class Type { NUL, BOOLEAN, INTEGER, REAL, STRING, ARRAY, OBJECT };
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;

  JsonValue() = default;
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : value_(value) {}
  JsonValue(int value) : value_(static_cast<std::int64_t>(value)) {}
  JsonValue(unsigned value) : value_(static_cast<std::int64_t>(value)) {}
  JsonValue(std::int64_t value) : value_(value) {}
  JsonValue(std::uint64_t value) : value_(static_cast<std::int64_t>(value)) {}
  JsonValue(double value) : value_(value) {}
  JsonValue(const char* value) : value_(std::string(value)) {}
  JsonValue(std::string value) : value_(std::move(value)) {}
  JsonValue(Array value) : value_(std::move(value)) {}
  JsonValue(Object value) : value_(std::move(value)) {}

  Type type() const { return static_cast<Type>(value_.index()); }
  bool isNull() const { return type() == Type::NUL; }

  /** Accessors throw std::runtime_error naming the expected and the actual type. */
  bool asBool() const;
  std::int64_t asInteger() const;
  double asNumber() const;  ///< an INTEGER or a REAL
  const std::string& asString() const;
  const Array& asArray() const;
  const Object& asObject() const;

  /** The member `key` of an object, or nullptr when absent (throws when this is not an object). */
  const JsonValue* find(const std::string& key) const;

  /** Appends a member to an object (turning a null value into an empty object first). */
  JsonValue& set(const std::string& key, JsonValue value);

  /** Indented JSON text. */
  std::string dump(int indent = 2) const;

  /** Strict RFC 8259 parsing of a whole document; throws std::invalid_argument naming the offset and
   * what was expected. */
  static JsonValue parse(const std::string& text);

 private:
  void dumpTo(std::string& out, int indent, int depth) const;

  std::variant<std::monostate, bool, std::int64_t, double, std::string, Array, Object> value_;
};

std::string toString(JsonValue::Type type);

}  // namespace rmpd::bench
