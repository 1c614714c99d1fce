#include "common/geometry/ConvexHull.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <stdexcept>

namespace rmpd {

namespace {

/** Whether the points span a volume: their spread across the flattest direction is more than a
 * millionth of their extent (qhull rejects flat input with an error instead). */
bool spansVolume(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::Vector3d spread = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  return spread.minCoeff() > 1e-12 * spread.maxCoeff() && spread.maxCoeff() > 0.0;
}

/** qhull's state for one hull, freed however the construction ends. */
class Qhull {
 public:
  Qhull() {
    qh_zero(&qh_, nullptr);
    // qhull reports errors on a stream; they are ours to turn into "no hull", not to print.
    errors_ = std::fopen("/dev/null", "w");
  }
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int longCount = 0;
    int longBytes = 0;
    qh_memfreeshort(&qh_, &longCount, &longBytes);
    if (errors_ != nullptr) std::fclose(errors_);
  }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;

  /// "Qt": triangulated facets, as FCL's validation of a watertight convex wants.
  bool build(std::vector<coordT>& coordinates) {
    char flags[] = "qhull Qt";
    return qh_new_qhull(&qh_, 3, static_cast<int>(coordinates.size() / 3), coordinates.data(), False, flags,
                        nullptr, errors_) == 0;
  }
  qhT* get() { return &qh_; }

 private:
  qhT qh_;
  FILE* errors_ = nullptr;
};

}  // namespace

std::shared_ptr<const fcl::Convexd> makeConvexHull(const std::vector<Eigen::Vector3d>& points) {
  if (!spansVolume(points)) return nullptr;
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const auto& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  Qhull hull;
  if (!hull.build(coordinates)) return nullptr;
  qhT* qh = hull.get();

  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
  std::vector<int> index(static_cast<std::size_t>(qh->num_points), -1);
  for (vertexT* vertex = qh->vertex_list; vertex != nullptr && vertex->next != nullptr;
       vertex = vertex->next) {
    const int id = qh_pointid(qh, vertex->point);
    index[static_cast<std::size_t>(id)] = static_cast<int>(vertices->size());
    vertices->push_back(points[static_cast<std::size_t>(id)]);
  }
  auto faces = std::make_shared<std::vector<int>>();
  int faceCount = 0;
  for (facetT* facet = qh->facet_list; facet != nullptr && facet->next != nullptr; facet = facet->next) {
    if (qh_setsize(qh, facet->vertices) != 3) return nullptr;  // "Qt" triangulates every facet
    int corner[3];
    for (int k = 0; k < 3; ++k)
      corner[k] = index[static_cast<std::size_t>(
          qh_pointid(qh, static_cast<vertexT*>(facet->vertices->e[k].p)->point))];
    // Counter-clockwise seen from outside, as FCL's faces are: along qhull's outward normal.
    const Eigen::Vector3d& a = (*vertices)[static_cast<std::size_t>(corner[0])];
    const Eigen::Vector3d& b = (*vertices)[static_cast<std::size_t>(corner[1])];
    const Eigen::Vector3d& c = (*vertices)[static_cast<std::size_t>(corner[2])];
    const Eigen::Vector3d outward(facet->normal[0], facet->normal[1], facet->normal[2]);
    if ((b - a).cross(c - a).dot(outward) < 0.0) std::swap(corner[1], corner[2]);
    faces->insert(faces->end(), {3, corner[0], corner[1], corner[2]});
    ++faceCount;
  }
  try {
    return std::make_shared<const fcl::Convexd>(vertices, faceCount, faces, /*throw_if_invalid=*/true);
  } catch (const std::exception&) {
    return nullptr;  // not watertight: FCL's support search would walk a broken graph
  }
}

}  // namespace rmpd
