#include "client/json/JsonWriter.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace rmpd {

JsonWriter& JsonWriter::beginObject() {
  beforeValue();
  out_ += '{';
  frames_.push_back(Frame::OBJECT);
  first_ = true;
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  if (frames_.empty() || frames_.back() != Frame::OBJECT || keyPending_)
    throw std::logic_error("JsonWriter: endObject() outside an object or after a key");
  frames_.pop_back();
  out_ += '}';
  first_ = false;
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  beforeValue();
  out_ += '[';
  frames_.push_back(Frame::ARRAY);
  first_ = true;
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  if (frames_.empty() || frames_.back() != Frame::ARRAY)
    throw std::logic_error("JsonWriter: endArray() outside an array");
  frames_.pop_back();
  out_ += ']';
  first_ = false;
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  if (frames_.empty() || frames_.back() != Frame::OBJECT || keyPending_)
    throw std::logic_error("JsonWriter: key() outside an object or twice in a row");
  if (!first_) out_ += ", ";
  out_ += quote(name);
  out_ += ": ";
  keyPending_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view text) {
  raw(quote(text));
  return *this;
}

JsonWriter& JsonWriter::value(double number) {
  if (!std::isfinite(number)) return null();
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, number);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  // Keep floats recognisable as floats ("1.0", not "1") so that readers typing by syntax agree.
  if (text.find_first_of(".eE") == std::string_view::npos) {
    raw(std::string(text) + ".0");
  } else {
    raw(text);
  }
  return *this;
}

JsonWriter& JsonWriter::value(std::int64_t number) {
  raw(std::to_string(number));
  return *this;
}

JsonWriter& JsonWriter::value(std::uint64_t number) {
  raw(std::to_string(number));
  return *this;
}

JsonWriter& JsonWriter::value(bool flag) {
  raw(flag ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::null() {
  raw("null");
  return *this;
}

const std::string& JsonWriter::str() const {
  if (!frames_.empty()) throw std::logic_error("JsonWriter: document still has an open object or array");
  return out_;
}

void JsonWriter::beforeValue() {
  if (frames_.empty()) {
    if (!out_.empty()) throw std::logic_error("JsonWriter: a second top-level value");
    return;
  }
  if (frames_.back() == Frame::OBJECT) {
    if (!keyPending_) throw std::logic_error("JsonWriter: a value in an object needs a key first");
    keyPending_ = false;
  } else if (!first_) {
    out_ += ", ";
  }
  first_ = false;
}

void JsonWriter::raw(std::string_view text) {
  beforeValue();
  out_ += text;
}

std::string JsonWriter::quote(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\r':
        quoted += "\\r";
        break;
      case '\t':
        quoted += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          quoted += "\\u00";
          quoted += kHex[(c >> 4) & 0xf];
          quoted += kHex[c & 0xf];
        } else {
          quoted += c;  // UTF-8 passes through unchanged, as JSON allows
        }
    }
  }
  quoted += '"';
  return quoted;
}

}  // namespace rmpd
