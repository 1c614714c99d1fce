#pragma once

#include <string>
#include <string_view>

#include "common/core/OccupancyGrid.h"

namespace rmpd {

/** Loads a Netpbm image as an occupancy grid: PGM (P2 ASCII, P5 binary) and PPM (P3, P6), 8 or 16
 * bits per sample, and PBM (P1, P4) since many occupancy maps are stored that way. Dark is obstacle:
 * a pixel whose luminance (Rec. 601 weights for colour) is below half of the image's maximum value.
 * Rows are flipped so that row 0 of the grid is the image's bottom row; cell size 1, origin 0.
 *
 * Throws std::runtime_error naming the file and the problem (missing, unreadable, not a Netpbm
 * image, bad header, truncated or out-of-range pixel data, too large). */
OccupancyGrid loadBitmapImage(const std::string& path);

/** The same from the image's bytes; `path` names the image in errors. */
OccupancyGrid bitmapImageFromBytes(std::string_view data, const std::string& path);

/** Writes `grid` as a binary 8-bit PGM (P5): obstacles black (0), free cells white (255), top row
 * first, so that loadBitmapImage() reads back the same grid. Throws std::runtime_error naming the
 * file when it cannot be written, std::invalid_argument when the grid is malformed. */
void writePgm(const OccupancyGrid& grid, const std::string& path);

}  // namespace rmpd
