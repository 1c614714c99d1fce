#include "common/core/SafetyCertificates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ob = ompl::base;

namespace rmpd {

namespace {

// The certificates of one cell a look-up weighs at most (see lowerBound()).
constexpr std::size_t kMaxWeighed = 512;

}  // namespace

SafetyCertificates::SafetyCertificates(ob::SpaceInformation* si, const ClearanceOracle& oracle, double largestSlack,
                                       std::size_t capacity)
    : si_(si), oracle_(oracle), cellSize_(largestSlack), capacity_(capacity) {
  if (si_ == nullptr) throw std::invalid_argument("SafetyCertificates: no space information");
  if (!(largestSlack > 0.0) || !std::isfinite(largestSlack))
    throw std::invalid_argument("SafetyCertificates: the largest slack must be positive and finite");
}

SafetyCertificates::~SafetyCertificates() {
  for (const Certificate& c : certificates_) si_->freeState(c.state);
}

SafetyCertificates::CellKey SafetyCertificates::cellOf(const Eigen::Vector3d& point, int dx, int dy, int dz) const {
  // 21 bits a coordinate: cells of a robot's quarter radius span a million of them each way, far
  // beyond any scene's bounds; a wrapped index only makes two cells share a bucket, never a miss.
  const auto index = [&](double v, int d) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cellSize_)) + d) & 0x1fffffu;
  };
  return index(point.x(), dx) | (index(point.y(), dy) << 21) | (index(point.z(), dz) << 42);
}

SafetyCertificates::Bound SafetyCertificates::lowerBound(const ob::State* state) const {
  Bound best{-std::numeric_limits<double>::infinity(), false};
  const Eigen::Vector3d point = oracle_.robotPoint(state);
  if (!point.allFinite()) return best;
  const std::lock_guard<std::mutex> lock(mutex_);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto cell = cells_.find(cellOf(point, dx, dy, dz));
        if (cell == cells_.end()) continue;
        // Newest first, and no more than kMaxWeighed of them: where a proof bisected a motion that
        // grazes an obstacle, thousands of certificates crowd one cell, and a look-up that weighed
        // them all would cost more than the query it saves (an arm's, on the pruning tree). The
        // newest lie nearest the states asked about next.
        const auto& indices = cell->second;
        const std::size_t oldest = indices.size() > kMaxWeighed ? indices.size() - kMaxWeighed : 0;
        for (std::size_t k = indices.size(); k-- > oldest;) {
          const Certificate& c = certificates_[indices[k]];
          // The robot point's own displacement is a lower bound on the sweep: most certificates of a
          // neighbouring cell are ruled out before the sweep bound is computed.
          if (c.slack - (c.point - point).norm() <= std::max(best.slack, 0.0)) continue;
          if (c.exact && si_->equalStates(c.state, state)) return {c.slack, true};
          best.slack = std::max(best.slack, c.slack - oracle_.sweepBound(c.state, state));
        }
      }
  return best;
}

void SafetyCertificates::add(const ob::State* state, double slack, bool exact) {
  if (!(slack > 0.0)) return;
  const Eigen::Vector3d point = oracle_.robotPoint(state);
  if (!point.allFinite()) return;
  if (slack > cellSize_) {
    slack = cellSize_;  // a certificate may only reach the neighbouring cells
    exact = false;
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  if (certificates_.size() >= capacity_) return;
  certificates_.push_back({si_->cloneState(state), point, slack, exact});
  cells_[cellOf(point, 0, 0, 0)].push_back(certificates_.size() - 1);
}

std::size_t SafetyCertificates::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return certificates_.size();
}

}  // namespace rmpd
