// Replays a fuzz target's seed corpus and the inputs that once made it fail, in the ordinary build
// (no clang, no libFuzzer): every crash a fuzzing run found stays a regression test.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputsIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != "README.md") files.push_back(entry.path());
  return files;
}

TEST(FuzzReplay, EverySeedAndEveryRegressionInputIsAcceptedOrRefusedWithAMessage) {
  const std::vector<fs::path> seeds = inputsIn(RMPD_FUZZ_CORPUS_DIR);
  ASSERT_FALSE(seeds.empty()) << "no seeds in " << RMPD_FUZZ_CORPUS_DIR;
  std::vector<fs::path> inputs = seeds;
  for (const auto& regression : inputsIn(RMPD_FUZZ_REGRESSION_DIR)) inputs.push_back(regression);
  for (const auto& file : inputs) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A crash, a sanitizer report or an uncaught exception fails the test; refusals are caught
    // inside the target.
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
}

}  // namespace
