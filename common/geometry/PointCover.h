#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rmpd {

/** A robot's (or a link's) surface points grouped into balls, so that a distance field can be read
 * at all of them with fewer reads (SignedDistanceField::largestPenetration): a ball whose center is
 * far enough from the obstacles, given how fast the field can change over the ball's radius, holds
 * no point nearer to them than one already read.
 *
 * The first `centers` points are a farthest-point traversal (moveFarthestFirst), so the centers
 * cover the whole set about evenly and a query that stops at the first point past a threshold meets
 * every part of the robot within its first reads. Every other point joins the ball of its nearest
 * center; they follow the centers ball by ball, each ball's points in their original order (for the
 * surface samplers spatially coherent, so that neighbouring reads share cache lines). Deterministic. */
class PointCover {
 public:
  struct Ball {
    std::size_t begin = 0;  ///< the ball's points other than its center: points()[begin, end)
    std::size_t end = 0;
    double radius = 0.0;  ///< the largest distance of those from the center
  };

  PointCover() = default;
  /** Groups `points` around coverCenters(points.size()) centers, as the scenes do. */
  explicit PointCover(std::vector<Eigen::Vector3d> points);
  /** Groups `points` around min(centers, points.size()) centers. O(centers * points.size()). */
  PointCover(std::vector<Eigen::Vector3d> points, std::size_t centers);

  /// The centers first, then the balls' other points.
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  /// balls()[k] is the ball around points()[k].
  const std::vector<Ball>& balls() const { return balls_; }
  bool empty() const { return points_.empty(); }

 private:
  void build(std::vector<Eigen::Vector3d> points, std::size_t centers);

  std::vector<Eigen::Vector3d> points_;
  std::vector<Ball> balls_;
};

/** How many centers the scenes cover `points` points with: 64, but at least 15 points a ball (an
 * arm's link holds 40-190 points, a rigid robot 1,000). */
std::size_t coverCenters(std::size_t points);

}  // namespace rmpd
