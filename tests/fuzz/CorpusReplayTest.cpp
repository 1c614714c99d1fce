// Replays every fuzz target's seed corpus and the inputs that once made it fail, in the ordinary
// build (no clang, no libFuzzer): every crash a fuzzing run found stays a regression test. The
// targets' entry points are renamed here (rmpdFuzz_<target>, tests/fuzz/CMakeLists.txt), so that all
// of them live in this one program.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int rmpdFuzz_bitmap_image(const std::uint8_t* data, std::size_t size);
extern "C" int rmpdFuzz_ompl_app_config(const std::uint8_t* data, std::size_t size);
extern "C" int rmpdFuzz_scene_manifest(const std::uint8_t* data, std::size_t size);
extern "C" int rmpdFuzz_stored_scene(const std::uint8_t* data, std::size_t size);
extern "C" int rmpdFuzz_wire_scene(const std::uint8_t* data, std::size_t size);
extern "C" int rmpdFuzz_plan_request(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

struct Target {
  const char* name;
  int (*run)(const std::uint8_t*, std::size_t);
};

std::vector<fs::path> inputsIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

class FuzzReplay : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, EverySeedAndEveryRegressionInputIsAcceptedOrRefusedWithAMessage) {
  const fs::path dir(RMPD_FUZZ_DIR);
  std::vector<fs::path> inputs = inputsIn(dir / "corpus" / GetParam().name);
  ASSERT_FALSE(inputs.empty()) << "no seeds in " << (dir / "corpus" / GetParam().name);
  for (const auto& regression : inputsIn(dir / "regressions" / GetParam().name)) inputs.push_back(regression);
  for (const auto& file : inputs) {
    SCOPED_TRACE(file.string());
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // A crash, a sanitizer report or an uncaught exception fails the test; refusals are caught
    // inside the target.
    GetParam().run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay,
                         ::testing::Values(Target{"bitmap_image", rmpdFuzz_bitmap_image},
                                           Target{"ompl_app_config", rmpdFuzz_ompl_app_config},
                                           Target{"scene_manifest", rmpdFuzz_scene_manifest},
                                           Target{"stored_scene", rmpdFuzz_stored_scene},
                                           Target{"wire_scene", rmpdFuzz_wire_scene},
                                           Target{"plan_request", rmpdFuzz_plan_request}),
                         [](const ::testing::TestParamInfo<Target>& target) { return std::string(target.param.name); });

}  // namespace
