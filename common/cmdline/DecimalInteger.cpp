#include "common/cmdline/DecimalInteger.h"

#include <charconv>
#include <cstdint>
#include <string>

namespace rmpd::cmdline {

DecimalInteger::DecimalInteger() : CLI::Validator("") {
  func_ = [](std::string& text) -> std::string {
    const bool digitsOnly = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
    std::uint64_t value = 0;
    if (!digitsOnly || std::from_chars(text.data(), text.data() + text.size(), value).ec != std::errc())
      return "expects a non-negative integer, got '" + text + "'";
    // CLI11 converts with base 0: without this a leading zero would make the rest octal.
    text = std::to_string(value);
    return {};
  };
}

}  // namespace rmpd::cmdline
