#include "common/geometry/PointCover.h"

#include <algorithm>
#include <limits>

#include "common/geometry/FarthestPointOrder.h"

namespace rmpd {

PointCover::PointCover(std::vector<Eigen::Vector3d> points) {
  const std::size_t centers = coverCenters(points.size());
  build(std::move(points), centers);
}

PointCover::PointCover(std::vector<Eigen::Vector3d> points, std::size_t centers) {
  build(std::move(points), centers);
}

void PointCover::build(std::vector<Eigen::Vector3d> points, std::size_t centers) {
  centers = std::min(centers, points.size());
  moveFarthestFirst(points, centers);
  // ball[i]: the center nearest points[i], for each point after the centers (ties to the lower index).
  std::vector<std::size_t> ball(points.size(), 0);
  std::vector<std::size_t> count(centers, 0);
  balls_.assign(centers, Ball{});
  for (std::size_t i = centers; i < points.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < centers; ++k) {
      const double d = (points[i] - points[k]).squaredNorm();
      if (d < nearest) {
        nearest = d;
        ball[i] = k;
      }
    }
    ++count[ball[i]];
  }
  std::size_t next = centers;
  for (std::size_t k = 0; k < centers; ++k) {
    balls_[k].begin = balls_[k].end = next;
    next += count[k];
  }
  points_.resize(points.size());
  std::copy(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(centers), points_.begin());
  for (std::size_t i = centers; i < points.size(); ++i) {
    Ball& b = balls_[ball[i]];
    points_[b.end++] = points[i];
    b.radius = std::max(b.radius, (points[i] - points[ball[i]]).norm());
  }
}

std::size_t coverCenters(std::size_t points) {
  // Enough centers to cover a robot at an eighth of its size, few enough that a query's first reads
  // stay cheap; and a ball's bound costs about what reading a few of its points does.
  constexpr std::size_t kMostCenters = 64;
  constexpr std::size_t kPointsPerBall = 15;
  return std::min(kMostCenters, std::max<std::size_t>(1, points / kPointsPerBall));
}

}  // namespace rmpd
