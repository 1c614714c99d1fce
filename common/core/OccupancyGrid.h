#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rmpd {

/** A 2D occupancy bitmap. Cell (ix, iy) covers the square
 * [originX + ix*cellSize, originX + (ix+1)*cellSize) x [originY + iy*cellSize, ...); row iy = 0 is
 * the bottom row (image loaders flip, since images store the top row first). */
struct OccupancyGrid {
  int width = 0;
  int height = 0;
  double cellSize = 1.0;
  double originX = 0.0;
  double originY = 0.0;
  std::vector<std::uint8_t> occupied;  ///< width*height, row-major from the bottom row; 1 = obstacle

  bool empty() const { return width <= 0 || height <= 0; }
  bool isOccupied(int ix, int iy) const { return occupied[static_cast<std::size_t>(iy) * width + ix] != 0; }

  /** Throws std::invalid_argument naming `what` and the problem (sizes, cell size, data length). */
  void validate(const std::string& what) const;
};

}  // namespace rmpd
