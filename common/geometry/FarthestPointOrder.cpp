#include "common/geometry/FarthestPointOrder.h"

#include <algorithm>
#include <utility>

namespace rmpd {

void moveFarthestFirst(std::vector<Eigen::Vector3d>& points, std::size_t count) {
  const std::size_t n = points.size();
  count = std::min(count, n);
  if (count == 0) return;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(n);
  // gap[i]: squared distance of points[i] to the nearest point chosen so far (before the first, to
  // the centroid, which is no point of the set).
  std::vector<double> gap(n);
  for (std::size_t i = 0; i < n; ++i) gap[i] = (points[i] - centroid).squaredNorm();
  std::vector<char> chosen(n, 0);
  std::vector<std::size_t> order;
  order.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t best = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!chosen[i] && (best == n || gap[i] > gap[best])) best = i;
    chosen[best] = 1;
    order.push_back(best);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = (points[i] - points[best]).squaredNorm();
      gap[i] = k == 0 ? d : std::min(gap[i], d);
    }
  }
  std::vector<Eigen::Vector3d> result;
  result.reserve(n);
  for (const std::size_t i : order) result.push_back(points[i]);
  for (std::size_t i = 0; i < n; ++i)
    if (!chosen[i]) result.push_back(points[i]);
  points = std::move(result);
}

}  // namespace rmpd
