// The Netpbm loader (PBM, PGM, PPM) that `rmpd scene put map.pgm` and .pbtxt manifests use.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string_view>

#include "common/bitmap/BitmapImage.h"
#include "tests/fuzz/FuzzFixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rmpd::OccupancyGrid grid =
        rmpd::bitmapImageFromBytes(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pgm");
    grid.validate("fuzz.pgm");  // what the loader returns is a grid the planners accept
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
  }
  return 0;
}
