#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace rmpd {

/** The 1D squared distance transform of Felzenszwalb and Huttenlocher ("Distance Transforms of
 * Sampled Functions", Theory of Computing 8, 2012), by the lower envelope of parabolas:
 * d[q] = min_p ((q - p)^2 + f[p]) over the entries p whose f is finite, and site[q] = the p that
 * attains it. With no finite entry, every d is +infinity and every site -1. `f` and `d` are strided
 * views of n entries (they may not overlap); `site` may be null; `v` and `z` are scratch, resized
 * here. Linear time. The bitmaps' distance transform and the signed distance field's far field
 * both run it along each axis in turn. */
template <class Real>
void squaredDistanceTransform1d(const Real* f, std::size_t fStride, Real* d, std::size_t dStride, int n, int* site,
                                std::vector<int>& v, std::vector<double>& z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  v.resize(static_cast<std::size_t>(n > 0 ? n : 0));
  z.resize(static_cast<std::size_t>(n > 0 ? n : 0) + 1);
  const auto at = [&](int i) { return static_cast<double>(f[static_cast<std::size_t>(i) * fStride]); };
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const double fq = at(q);
    if (!(fq < kInf)) continue;  // no parabola rooted here
    // Pop the parabolas the new one hides; the first one (z = -inf) is never popped.
    double s = -kInf;
    while (k >= 0) {
      const int p = v[static_cast<std::size_t>(k)];
      s = ((fq + static_cast<double>(q) * q) - (at(p) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<std::size_t>(k)] = q;
    z[static_cast<std::size_t>(k)] = k == 0 ? -kInf : s;
    z[static_cast<std::size_t>(k) + 1] = kInf;
  }
  for (int q = 0, j = 0; q < n; ++q) {
    Real& out = d[static_cast<std::size_t>(q) * dStride];
    if (k < 0) {
      out = std::numeric_limits<Real>::infinity();
      if (site != nullptr) site[q] = -1;
      continue;
    }
    while (z[static_cast<std::size_t>(j) + 1] < q) ++j;
    const int p = v[static_cast<std::size_t>(j)];
    const double diff = q - p;
    out = static_cast<Real>(diff * diff + at(p));
    if (site != nullptr) site[q] = p;
  }
}

}  // namespace rmpd
