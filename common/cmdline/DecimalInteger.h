#pragma once

#include <CLI/CLI.hpp>  // CLI11 2.1's part headers do not stand alone

namespace rmpd::cmdline {

/** Integer options' syntax: decimal digits only, the value within 64 bits. A transform, so that it
 * runs before CLI11 converts the text and before any CLI::Range on the option.
 *
 * Why not CLI11's conversion alone: in 2.1 it reads integers with strtoull(text, 0), so "010" is 8
 * and "0x10" is 16, it accepts leading blanks, and for a 64-bit option "-1" wraps to 2^64 - 1 and
 * an overflow is taken as 2^64 - 1. Here leading zeros are dropped ("010" is 10, as the parsers
 * before CLI11 read it) and everything else is refused by name.
 *
 * Tools pair it with a CLI::Range whose description is emptied (it would follow the option's
 * placeholder in --help as "UINT in [1 - 256]"; the option's help states the range instead). */
class DecimalInteger : public CLI::Validator {
 public:
  DecimalInteger();
};

}  // namespace rmpd::cmdline
