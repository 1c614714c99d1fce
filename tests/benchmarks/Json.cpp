#include "tests/benchmarks/Json.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace rmpd::bench {

std::string toString(JsonValue::Type type) {
  switch (type) {
    case JsonValue::Type::NUL: return "null";
    case JsonValue::Type::BOOLEAN: return "boolean";
    case JsonValue::Type::INTEGER: return "integer";
    case JsonValue::Type::REAL: return "real";
    case JsonValue::Type::STRING: return "string";
    case JsonValue::Type::ARRAY: return "array";
    case JsonValue::Type::OBJECT: return "object";
  }
  return "?";
}

namespace {

[[noreturn]] void wrongType(JsonValue::Type expected, JsonValue::Type actual) {
  throw std::runtime_error("JSON value is " + toString(actual) + ", expected " + toString(expected));
}

void appendEscaped(std::string& out, const std::string& text) {
  out += '"';
  for (unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

void appendReal(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  // Keep a real a real for typed readers: "12" would read back as an integer.
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  out += text;
}

class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  JsonValue document() {
    JsonValue value = parseValue(0);
    skipSpace();
    if (pos_ != text_.size()) fail("end of document");
    return value;
  }

 private:
  // Deep enough for any report; stops a hostile file from exhausting the stack.
  static constexpr int kMaxDepth = 64;

  [[noreturn]] void fail(const std::string& expected) const {
    throw std::invalid_argument("JSON parse error at offset " + std::to_string(pos_) + ": expected " + expected);
  }

  void skipSpace() {
    while (pos_ < text_.size() &&
           (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' || text_[pos_] == '\r'))
      ++pos_;
  }

  bool consume(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  void expectLiteral(const std::string& literal) {
    if (text_.compare(pos_, literal.size(), literal) != 0) fail("'" + literal + "'");
    pos_ += literal.size();
  }

  JsonValue parseValue(int depth) {
    if (depth > kMaxDepth) fail("less nesting");
    skipSpace();
    if (pos_ >= text_.size()) fail("a value");
    const char c = text_[pos_];
    if (c == '{') return parseObject(depth);
    if (c == '[') return parseArray(depth);
    if (c == '"') return JsonValue(parseString());
    if (c == 't') return expectLiteral("true"), JsonValue(true);
    if (c == 'f') return expectLiteral("false"), JsonValue(false);
    if (c == 'n') return expectLiteral("null"), JsonValue(nullptr);
    if (c == '-' || (c >= '0' && c <= '9')) return parseNumber();
    fail("a value");
  }

  JsonValue parseObject(int depth) {
    ++pos_;
    JsonValue::Object members;
    if (consume('}')) return JsonValue(std::move(members));
    do {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') fail("a member name");
      std::string key = parseString();
      if (!consume(':')) fail("':'");
      members.emplace_back(std::move(key), parseValue(depth + 1));
    } while (consume(','));
    if (!consume('}')) fail("',' or '}'");
    return JsonValue(std::move(members));
  }

  JsonValue parseArray(int depth) {
    ++pos_;
    JsonValue::Array items;
    if (consume(']')) return JsonValue(std::move(items));
    do {
      items.push_back(parseValue(depth + 1));
    } while (consume(','));
    if (!consume(']')) fail("',' or ']'");
    return JsonValue(std::move(items));
  }

  static void appendUtf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  unsigned parseHex4() {
    if (pos_ + 4 > text_.size()) fail("four hex digits");
    unsigned code = 0;
    const auto result = std::from_chars(text_.data() + pos_, text_.data() + pos_ + 4, code, 16);
    if (result.ptr != text_.data() + pos_ + 4) fail("four hex digits");
    pos_ += 4;
    return code;
  }

  std::string parseString() {
    ++pos_;  // the opening quote
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) fail("a closing '\"'");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("no control character inside a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) fail("an escape");
      const char e = text_[pos_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned code = parseHex4();
          if (code >= 0xD800 && code < 0xDC00) {
            expectLiteral("\\u");
            const unsigned low = parseHex4();
            if (low < 0xDC00 || low >= 0xE000) fail("a low surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, code);
          break;
        }
        default: fail("a valid escape");
      }
    }
  }

  JsonValue parseNumber() {
    const std::size_t start = pos_;
    bool real = false;
    if (text_[pos_] == '-') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
    } else {
      if (pos_ >= text_.size() || text_[pos_] < '1' || text_[pos_] > '9') fail("a digit");
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    if (pos_ < text_.size() && text_[pos_] == '.') {
      real = true;
      ++pos_;
      if (pos_ >= text_.size() || !std::isdigit(static_cast<unsigned char>(text_[pos_]))) fail("a digit after '.'");
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      real = true;
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (pos_ >= text_.size() || !std::isdigit(static_cast<unsigned char>(text_[pos_]))) fail("an exponent");
      while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    if (real) {
      double value = 0.0;
      if (std::from_chars(first, last, value).ptr != last) fail("a real number in range");
      return JsonValue(value);
    }
    std::int64_t value = 0;
    if (std::from_chars(first, last, value).ptr != last) fail("an integer in range");
    return JsonValue(value);
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

}  // namespace

bool JsonValue::asBool() const {
  if (type() != Type::BOOLEAN) wrongType(Type::BOOLEAN, type());
  return std::get<bool>(value_);
}

std::int64_t JsonValue::asInteger() const {
  if (type() != Type::INTEGER) wrongType(Type::INTEGER, type());
  return std::get<std::int64_t>(value_);
}

double JsonValue::asNumber() const {
  if (type() == Type::INTEGER) return static_cast<double>(std::get<std::int64_t>(value_));
  if (type() != Type::REAL) wrongType(Type::REAL, type());
  return std::get<double>(value_);
}

const std::string& JsonValue::asString() const {
  if (type() != Type::STRING) wrongType(Type::STRING, type());
  return std::get<std::string>(value_);
}

const JsonValue::Array& JsonValue::asArray() const {
  if (type() != Type::ARRAY) wrongType(Type::ARRAY, type());
  return std::get<Array>(value_);
}

const JsonValue::Object& JsonValue::asObject() const {
  if (type() != Type::OBJECT) wrongType(Type::OBJECT, type());
  return std::get<Object>(value_);
}

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& member : asObject())
    if (member.first == key) return &member.second;
  return nullptr;
}

JsonValue& JsonValue::set(const std::string& key, JsonValue value) {
  if (isNull()) value_ = Object{};
  if (type() != Type::OBJECT) wrongType(Type::OBJECT, type());
  auto& members = std::get<Object>(value_);
  members.emplace_back(key, std::move(value));
  return members.back().second;
}

std::string JsonValue::dump(int indent) const {
  std::string out;
  dumpTo(out, indent, 0);
  out += '\n';
  return out;
}

void JsonValue::dumpTo(std::string& out, int indent, int depth) const {
  const auto newline = [&](int level) {
    if (indent <= 0) return;
    out += '\n';
    out.append(static_cast<std::size_t>(indent * level), ' ');
  };
  switch (type()) {
    case Type::NUL: out += "null"; return;
    case Type::BOOLEAN: out += std::get<bool>(value_) ? "true" : "false"; return;
    case Type::INTEGER: out += std::to_string(std::get<std::int64_t>(value_)); return;
    case Type::REAL: appendReal(out, std::get<double>(value_)); return;
    case Type::STRING: appendEscaped(out, std::get<std::string>(value_)); return;
    case Type::ARRAY: {
      const auto& items = std::get<Array>(value_);
      out += '[';
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        items[i].dumpTo(out, indent, depth + 1);
      }
      if (!items.empty()) newline(depth);
      out += ']';
      return;
    }
    case Type::OBJECT: {
      const auto& members = std::get<Object>(value_);
      out += '{';
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (i > 0) out += ',';
        newline(depth + 1);
        appendEscaped(out, members[i].first);
        out += indent > 0 ? ": " : ":";
        members[i].second.dumpTo(out, indent, depth + 1);
      }
      if (!members.empty()) newline(depth);
      out += '}';
      return;
    }
  }
}

JsonValue JsonValue::parse(const std::string& text) { return Parser(text).document(); }

}  // namespace rmpd::bench
