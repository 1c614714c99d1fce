#include "tests/integration/JsonValue.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace rmpd::test {

namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  JsonValue document() {
    JsonValue v = value();
    skipSpace();
    if (i_ != s_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool consume(char c) {
    skipSpace();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c) {
    if (!consume(c)) fail(std::string("expected '") + c + "'");
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) == 0) {
      i_ += w.size();
      return true;
    }
    return false;
  }

  JsonValue value() {
    skipSpace();
    if (i_ >= s_.size()) fail("unexpected end");
    JsonValue v;
    const char c = s_[i_];
    if (c == '{') {
      ++i_;
      v.kind = JsonValue::Kind::OBJECT;
      v.object = std::make_shared<JsonValue::Object>();
      if (consume('}')) return v;
      do {
        skipSpace();
        const std::string key = string();
        expect(':');
        if (!v.object->emplace(key, value()).second) fail("duplicate key '" + key + "'");
      } while (consume(','));
      expect('}');
    } else if (c == '[') {
      ++i_;
      v.kind = JsonValue::Kind::ARRAY;
      v.array = std::make_shared<JsonValue::Array>();
      if (consume(']')) return v;
      do v.array->push_back(value());
      while (consume(','));
      expect(']');
    } else if (c == '"') {
      v.kind = JsonValue::Kind::STRING;
      v.text = string();
    } else if (literal("true")) {
      v.kind = JsonValue::Kind::BOOL;
      v.boolean = true;
    } else if (literal("false")) {
      v.kind = JsonValue::Kind::BOOL;
    } else if (literal("null")) {
      v.kind = JsonValue::Kind::NUL;
    } else {
      number(v);
    }
    return v;
  }

  std::string string() {
    if (i_ >= s_.size() || s_[i_] != '"') fail("expected a string");
    ++i_;
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      char c = s_[i_++];
      if (c == '\\') {
        if (i_ >= s_.size()) fail("unterminated escape");
        c = s_[i_++];
        switch (c) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            if (i_ + 4 > s_.size()) fail("short \\u escape");
            const long code = std::strtol(s_.substr(i_, 4).c_str(), nullptr, 16);
            i_ += 4;
            out += code < 0x80 ? static_cast<char>(code) : '?';  // enough for checking messages
            break;
          }
          default:
            out += c;
        }
      } else {
        if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
        out += c;
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }

  void number(JsonValue& v) {
    const std::size_t begin = i_;
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    bool real = false;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        ++i_;
      } else if (c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-') {
        real = true;
        ++i_;
      } else {
        break;
      }
    }
    if (i_ == begin) fail("unexpected character");
    const std::string token = s_.substr(begin, i_ - begin);
    char* end = nullptr;
    v.number = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) fail("malformed number '" + token + "'");
    v.kind = real ? JsonValue::Kind::REAL : JsonValue::Kind::INTEGER;
  }

  const std::string& s_;
  std::size_t i_ = 0;
};

}  // namespace

const JsonValue& JsonValue::at(const std::string& key) const {
  if (kind != Kind::OBJECT) throw std::runtime_error("JSON: not an object (looking for '" + key + "')");
  const auto it = object->find(key);
  if (it == object->end()) throw std::runtime_error("JSON: no key '" + key + "'");
  return it->second;
}

std::vector<std::string> JsonValue::keys() const {
  std::vector<std::string> out;
  if (kind == Kind::OBJECT)
    for (const auto& entry : *object) out.push_back(entry.first);
  return out;
}

JsonValue parseJson(const std::string& text) {
  return Parser(text).document();
}

}  // namespace rmpd::test
