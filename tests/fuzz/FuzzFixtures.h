#pragma once

// What the fuzz targets share: the files a fuzzed scene file may name, the wire's sample bytes, and
// the one rule every target checks (an input is either accepted or refused with a message).

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

namespace rmpd::fuzz {

/** A directory of small files that fuzzed .cfg and .pbtxt inputs may name: `robot.obj` and
 * `world.obj` (boxes) and `map.pgm` (a 16 x 12 bitmap). Written by code once per process. */
const std::filesystem::path& fixtureDirectory();

/** False when `text` could name a file outside fixtureDirectory() (it holds a '/' or a '\\'): the
 * targets skip such inputs, since letting the fuzzer open any file of the machine would fuzz assimp
 * on whatever it finds (assimp is fuzzed by its own project) and could block on a device file. */
bool namesOnlyFixtureFiles(std::string_view text);

/** The bytes as text (inputs are not NUL-terminated). */
inline std::string textOf(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/** A refusal must say what is wrong: an exception without a message is a finding. With
 * RMPD_FUZZ_VERBOSE set, every refusal is printed. */
void requireMessage(const std::exception& refusal);

}  // namespace rmpd::fuzz
