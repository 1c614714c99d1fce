// The .pbtxt scene manifest (protobuf text format) behind `rmpd scene put FILE.pbtxt`.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "common/files/SceneManifest.h"
#include "tests/fuzz/FuzzFixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = rmpd::fuzz::textOf(data, size);
  if (!rmpd::fuzz::namesOnlyFixtureFiles(text)) return -1;  // not added to the corpus
  try {
    rmpd::sceneFromManifest(text, rmpd::fuzz::fixtureDirectory(), "'fuzz.pbtxt'", "fuzz");
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
  }
  return 0;
}
