#include "common/geometry/FieldSlopeMap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using V = Eigen::Vector3d;

// A grid whose sides are not multiples of a block, so that blocks end part-way and steep edges fall
// on block faces and on the grid's last node layers.
const Eigen::Vector3i kDims(19, 13, 11);

std::vector<std::int16_t> randomValues(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> value(-3000, 3000);
  std::vector<std::int16_t> values(static_cast<std::size_t>(kDims.prod()));
  for (auto& v : values) v = static_cast<std::int16_t>(value(rng));
  return values;
}

std::size_t at(int x, int y, int z) {
  return (static_cast<std::size_t>(z) * kDims.y() + static_cast<std::size_t>(y)) * kDims.x() +
         static_cast<std::size_t>(x);
}

/// The gradient bound of one cell from its own 12 edges: sqrt(sx^2 + sy^2 + sz^2).
double cellBound(const std::vector<std::int16_t>& v, int x, int y, int z, double scale) {
  double s[3] = {0, 0, 0};
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; j <= 1; ++j) {
      s[0] = std::max(s[0], std::abs(double(v[at(x + 1, y + i, z + j)]) - v[at(x, y + i, z + j)]));
      s[1] = std::max(s[1], std::abs(double(v[at(x + i, y + 1, z + j)]) - v[at(x + i, y, z + j)]));
      s[2] = std::max(s[2], std::abs(double(v[at(x + i, y + j, z + 1)]) - v[at(x + i, y + j, z)]));
    }
  return scale * std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
}

TEST(FieldSlopeMap, BoundsEveryCellsOwnGradientBoundAndAddsOneBeyondTheGrid) {
  const auto values = randomValues(9);
  const double quantum = 0.25;
  const double cell = 2.0;
  const rmpd::FieldSlopeMap map(values, kDims, quantum, cell);
  for (int z = 0; z + 1 < kDims.z(); ++z)
    for (int y = 0; y + 1 < kDims.y(); ++y)
      for (int x = 0; x + 1 < kDims.x(); ++x) {
        const double own = cellBound(values, x, y, z, quantum / cell);
        const V lo(x, y, z);
        // The cell alone, its closed box (which touches the next cells' faces), and a point inside it.
        EXPECT_GE(map.over(lo, lo + V(0.999, 0.999, 0.999)), own) << x << " " << y << " " << z;
        EXPECT_GE(map.over(lo, lo + V(1, 1, 1)), own) << x << " " << y << " " << z;
        EXPECT_GE(map.over(lo + V(0.5, 0.5, 0.5), lo + V(0.5, 0.5, 0.5)), own) << x << " " << y << " " << z;
      }
  // A box wholly inside the grid: no clamping term; one reaching past it: exactly one more.
  const V inside(4.2, 3.1, 2.7);
  EXPECT_LE(map.over(inside, inside), 6000.0 * quantum / cell * std::sqrt(3.0) * (1 + 1e-6))
      << "no more than the steepest edge the values allow, along all three axes";
  EXPECT_DOUBLE_EQ(map.over(V(-0.5, 0.5, 0.5), V(0.2, 0.6, 0.6)),
                   map.over(V(0, 0.5, 0.5), V(0.2, 0.6, 0.6)) + 1.0);
  EXPECT_DOUBLE_EQ(map.over(V(17.5, 11.5, 9.5), V(18.5, 12.0, 10.0)),
                   map.over(V(17.5, 11.5, 9.5), V(18.0, 12.0, 10.0)) + 1.0);
  EXPECT_TRUE(std::isinf(map.over(V(0, 0, std::nan("")), V(1, 1, 1))));
}

TEST(FieldSlopeMap, IsOneOverAPlanesCellsWhereItsValuesRiseOneCellACell) {
  // v = 64 * x quanta at quantum cell / 64: the field x itself, whose gradient is 1.
  std::vector<std::int16_t> values(static_cast<std::size_t>(kDims.prod()));
  for (int z = 0; z < kDims.z(); ++z)
    for (int y = 0; y < kDims.y(); ++y)
      for (int x = 0; x < kDims.x(); ++x) values[at(x, y, z)] = static_cast<std::int16_t>(64 * x);
  const rmpd::FieldSlopeMap map(values, kDims, 1.0 / 64.0, 1.0);
  EXPECT_NEAR(map.over(V(1, 1, 1), V(15, 10, 9)), 1.0, 1e-6);
}

TEST(FieldSlopeMap, RejectsAGridItsValuesDoNotFill) {
  EXPECT_THROW(rmpd::FieldSlopeMap(std::vector<std::int16_t>(10), kDims, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(rmpd::FieldSlopeMap(std::vector<std::int16_t>(4), Eigen::Vector3i(1, 2, 2), 1.0, 1.0),
               std::invalid_argument);
}

}  // namespace
