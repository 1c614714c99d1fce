#include "common/geometry/FarthestPointOrder.h"

#include <algorithm>
#include <utility>

namespace rmpd {

void orderFarthestFirst(std::vector<Eigen::Vector3d>& points) {
  const std::size_t n = points.size();
  if (n < 3) return;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(n);
  // gap[i]: squared distance of points[i] to the nearest point already placed (before the first, to
  // the centroid); the placed ones are points[0, placed), swapped there with their gaps.
  std::vector<double> gap(n);
  for (std::size_t i = 0; i < n; ++i) gap[i] = (points[i] - centroid).squaredNorm();
  std::vector<std::size_t> original(n);
  for (std::size_t i = 0; i < n; ++i) original[i] = i;
  for (std::size_t placed = 0; placed < n; ++placed) {
    std::size_t best = placed;
    for (std::size_t i = placed + 1; i < n; ++i)
      if (gap[i] > gap[best] || (gap[i] == gap[best] && original[i] < original[best])) best = i;
    std::swap(points[placed], points[best]);
    std::swap(gap[placed], gap[best]);
    std::swap(original[placed], original[best]);
    const Eigen::Vector3d chosen = points[placed];
    for (std::size_t i = placed + 1; i < n; ++i) {
      const double d = (points[i] - chosen).squaredNorm();
      gap[i] = placed == 0 ? d : std::min(gap[i], d);  // the centroid was no point of the set
    }
  }
}

}  // namespace rmpd
