#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rmpd {

/** A small streaming JSON writer: the CLI's one JSON dialect (no JSON library is packaged with the
 * project's dependencies, and the CLI only ever writes a few flat objects).
 *
 * Numbers are written in their shortest exact form (std::to_chars); a non-finite double becomes
 * null, since JSON has no NaN. Misuse (a value where a key is due, unbalanced ends) throws
 * std::logic_error. */
class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(double number);
  JsonWriter& value(std::int64_t number);
  JsonWriter& value(std::uint64_t number);
  JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  JsonWriter& value(unsigned number) { return value(static_cast<std::uint64_t>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& null();

  /** The document; throws std::logic_error while an object or array is still open. */
  const std::string& str() const;

  static std::string quote(std::string_view text);

 private:
  enum class Frame { OBJECT, ARRAY };
  void beforeValue();
  void raw(std::string_view text);

  std::string out_;
  std::vector<Frame> frames_;
  bool first_ = true;        // no element written yet in the innermost frame
  bool keyPending_ = false;  // a key was written and awaits its value
};

}  // namespace rmpd
