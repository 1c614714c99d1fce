#include "common/bitmap/DistanceTransform.h"

#include <limits>
#include <stdexcept>

#include "common/core/SquaredDistanceTransform1d.h"

namespace rmpd {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::vector<double> squaredDistanceTransform(const std::vector<std::uint8_t>& sites, int width, int height,
                                             std::uint8_t siteValue) {
  if (width <= 0 || height <= 0 || sites.size() != static_cast<std::size_t>(width) * height)
    throw std::invalid_argument("distance transform: grid size does not match its data");
  const auto w = static_cast<std::size_t>(width);
  std::vector<double> f(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) f[i] = sites[i] == siteValue ? 0.0 : kInf;

  // Separable: columns first, then rows of the column result.
  std::vector<double> columns(sites.size());
  std::vector<int> v;
  std::vector<double> z;
  for (int x = 0; x < width; ++x) squaredDistanceTransform1d(&f[x], w, &columns[x], w, height, nullptr, v, z);
  std::vector<double> result(sites.size());
  for (int y = 0; y < height; ++y)
    squaredDistanceTransform1d(&columns[y * w], 1, &result[y * w], 1, width, nullptr, v, z);
  return result;
}

}  // namespace rmpd
