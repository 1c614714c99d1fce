#pragma once

#include <cstdint>
#include <vector>

namespace rmpd {

/** Exact squared Euclidean distance transform of a width x height grid (Felzenszwalb and
 * Huttenlocher, "Distance Transforms of Sampled Functions", Theory of Computing 8, 2012): for every
 * cell, the squared distance in cells from its centre to the centre of the nearest cell whose
 * `sites` entry equals `siteValue`. Cells with no site anywhere get +infinity. Linear time. */
std::vector<double> squaredDistanceTransform(const std::vector<std::uint8_t>& sites, int width, int height,
                                             std::uint8_t siteValue);

}  // namespace rmpd
