#include "common/bitmap/DistanceTransform.h"

#include <limits>
#include <stdexcept>

namespace rmpd {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/** The 1D transform d(q) = min_p ((q - p)^2 + f(p)) by the lower envelope of parabolas. `f`, `d`
 * are strided views; `v` and `z` are scratch of size n and n + 1. */
void transform1d(const double* f, std::size_t fStride, double* d, std::size_t dStride, int n,
                 std::vector<int>& v, std::vector<double>& z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = f[q * fStride];
    if (fq == kInf) continue;  // no parabola rooted here
    double s = -kInf;
    while (k >= 0) {
      const int p = v[k];
      s = ((fq + double(q) * q) - (f[p * fStride] + double(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q * dStride] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double diff = q - v[j];
    d[q * dStride] = diff * diff + f[v[j] * fStride];
  }
}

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
  const int longest = width > height ? width : height;
  std::vector<int> v(static_cast<std::size_t>(longest));
  std::vector<double> z(static_cast<std::size_t>(longest) + 1);
  for (int x = 0; x < width; ++x) transform1d(&f[x], w, &columns[x], w, height, v, z);
  std::vector<double> result(sites.size());
  for (int y = 0; y < height; ++y) transform1d(&columns[y * w], 1, &result[y * w], 1, width, v, z);
  return result;
}

}  // namespace rmpd
