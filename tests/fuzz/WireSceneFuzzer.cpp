// A Scene sample as a server's reader receives it: Cyclone's decoding, idl/'s conversion (the key
// alone when the sample is malformed, so that its rejection can name the scene), then the checks
// SceneStore::offer() makes before anything is built.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "tests/fuzz/FuzzFixtures.h"
#include "tests/fuzz/WireCdr.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using Traits = rmpd::wire::Traits<rmpd::msg::Scene>;
  const auto sample = rmpd::fuzz::wireSampleFromCdr<rmpd::msg::Scene>(data, size);
  if (!sample) return 0;
  try {
    const rmpd::msg::Scene scene = Traits::fromWire(*sample);
    scene.description.validate();
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
    (void)Traits::keyOf(*sample);
  }
  return 0;
}
