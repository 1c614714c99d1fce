#include "common/core/OccupancyGrid.h"

#include <cmath>
#include <stdexcept>

namespace rmpd {

void OccupancyGrid::validate(const std::string& what) const {
  // 16k x 16k is far beyond any planning bitmap and keeps width*height well inside memory.
  constexpr int kMaxSide = 16384;
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    throw std::invalid_argument(what + ": bitmap size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1.." + std::to_string(kMaxSide));
  if (!(cellSize > 0.0) || !std::isfinite(cellSize))
    throw std::invalid_argument(what + ": bitmap cell size must be positive and finite");
  if (!std::isfinite(originX) || !std::isfinite(originY))
    throw std::invalid_argument(what + ": bitmap origin is not finite");
  if (occupied.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(what + ": bitmap holds " + std::to_string(occupied.size()) + " cells, expected " +
                                std::to_string(static_cast<std::size_t>(width) * height));
}

}  // namespace rmpd
