// The OMPL.app problem reader (.cfg) behind `rmpd scene put FILE.cfg` and `rmpd-bench --problem`.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "common/problems/OmplAppConfig.h"
#include "tests/fuzz/FuzzFixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = rmpd::fuzz::textOf(data, size);
  if (!rmpd::fuzz::namesOnlyFixtureFiles(text)) return -1;  // not added to the corpus
  try {
    rmpd::omplAppConfigFromText(text, rmpd::fuzz::fixtureDirectory(), "'fuzz.cfg'", "fuzz");
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
  }
  return 0;
}
