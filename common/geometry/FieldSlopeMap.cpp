#include "common/geometry/FieldSlopeMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace rmpd {

namespace {

/// The blocks holding a cell whose coordinate along an axis is `node - 1` or `node` (the cells an
/// edge from `node` along another axis borders), clamped to the `cells` cells of that axis.
std::array<int, 2> blocksBeside(int node, int cells) {
  const int below = std::clamp(node - 1, 0, cells - 1) / FieldSlopeMap::kBlockCells;
  const int above = std::clamp(node, 0, cells - 1) / FieldSlopeMap::kBlockCells;
  return {below, above};
}

}  // namespace

FieldSlopeMap::FieldSlopeMap(const std::vector<std::int16_t>& values, const Eigen::Vector3i& dims, double quantum,
                             double cell)
    : dims_(dims) {
  if ((dims.array() < 2).any() ||
      values.size() != static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) * dims.z())
    throw std::invalid_argument("FieldSlopeMap: the values do not fill a grid of at least 2 nodes a side");
  const Eigen::Vector3i cells = dims.array() - 1;
  for (int a = 0; a < 3; ++a) blocks_[a] = (cells[a] + kBlockCells - 1) / kBlockCells;
  // steepest[block][axis]: the largest difference, in quanta, along an edge of one of its cells.
  std::vector<std::array<int, 3>> steepest(static_cast<std::size_t>(blocks_.prod()), {0, 0, 0});
  const std::size_t stride[3] = {1, static_cast<std::size_t>(dims.x()),
                                 static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y())};
  int node[3];
  for (node[2] = 0; node[2] < dims.z(); ++node[2])
    for (node[1] = 0; node[1] < dims.y(); ++node[1])
      for (node[0] = 0; node[0] < dims.x(); ++node[0]) {
        const std::size_t k = node[0] * stride[0] + node[1] * stride[1] + node[2] * stride[2];
        for (int a = 0; a < 3; ++a) {
          if (node[a] + 1 >= dims[a]) continue;
          const int difference = std::abs(values[k + stride[a]] - values[k]);
          const int b = (a + 1) % 3;
          const int c = (a + 2) % 3;
          const std::array<int, 2> alongB = blocksBeside(node[b], cells[b]);
          const std::array<int, 2> alongC = blocksBeside(node[c], cells[c]);
          for (int i = 0; i < (alongB[0] == alongB[1] ? 1 : 2); ++i)
            for (int j = 0; j < (alongC[0] == alongC[1] ? 1 : 2); ++j) {
              int block[3];
              block[a] = node[a] / kBlockCells;
              block[b] = alongB[i];
              block[c] = alongC[j];
              int& s = steepest[blockIndex(block[0], block[1], block[2])][a];
              s = std::max(s, difference);
            }
        }
      }
  bounds_.resize(steepest.size());
  const double scale = quantum / cell;
  for (std::size_t i = 0; i < steepest.size(); ++i) {
    const Eigen::Vector3d s(steepest[i][0] * scale, steepest[i][1] * scale, steepest[i][2] * scale);
    // Rounded up, so that the float never falls below the bound it stores.
    bounds_[i] = std::nextafter(static_cast<float>(s.norm() * (1.0 + 1e-9)), std::numeric_limits<float>::max());
  }
}

double FieldSlopeMap::over(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  if (!lo.allFinite() || !hi.allFinite()) return std::numeric_limits<double>::infinity();
  int first[3];
  int last[3];
  bool beyond = false;
  for (int a = 0; a < 3; ++a) {
    const double top = dims_[a] - 1;
    beyond = beyond || !(lo[a] >= 0.0) || !(hi[a] <= top);
    const auto cellOf = [&](double x) { return std::min(static_cast<int>(std::clamp(x, 0.0, top)), dims_[a] - 2); };
    first[a] = cellOf(lo[a]) / kBlockCells;
    last[a] = cellOf(hi[a]) / kBlockCells;
  }
  float steepest = 0.0f;
  for (int z = first[2]; z <= last[2]; ++z)
    for (int y = first[1]; y <= last[1]; ++y)
      for (int x = first[0]; x <= last[0]; ++x) steepest = std::max(steepest, bounds_[blockIndex(x, y, z)]);
  return beyond ? steepest + 1.0 : steepest;
}

}  // namespace rmpd
