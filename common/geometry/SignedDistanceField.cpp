#include "common/geometry/SignedDistanceField.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "common/core/SquaredDistanceTransform1d.h"
#include "common/geometry/MeshWelding.h"
#include "common/geometry/TriangleDistance.h"

namespace rmpd {

namespace {

/// Radius of the exact narrow band, in cells. A cell the surface passes through has all 8 corners
/// within sqrt(3) cells of it, so the corners are exact wherever the sign can change; and a pose a few
/// cells from the walls, where the field's proof decides, reads cells whose corners are all exact, to
/// which readingErrorAt()'s tighter bound applies.
constexpr double kBandCells = 5.0;
// Between the nodes: the sum of w_i |p - n_i| over a cell's corners is at most half a diagonal, so a
// reading overstates its corners' distances by no more than that (the distance is 1-Lipschitz).
const double kHalfDiagonalCells = 0.5 * std::sqrt(3.0);
// Half the 64th of a cell the values are stored in; and the float storage of the steps' distances and
// the weld's 1e-9 of the mesh, far below another 64th.
constexpr double kRoundingCells = 1.0 / 128.0 + 1.0 / 64.0;

/// The skin of a sheet may not reach past 1.5 cells: band nodes at the band's edge (5 cells) then
/// stay positive, so the far field built on them is positive too.
constexpr double kMaxSkinCells = 1.5;

// Per-node flags: bits 0-2 "the edge to the next node along x/y/z crosses a triangle", then the
// inside label and the sheet mark.
constexpr std::uint8_t kInsideBit = 1u << 5;
constexpr std::uint8_t kSheetBit = 1u << 6;
// Per-node votes: bits 0-1 how many axes' parities say inside, bits 2-3 how many axes voted.
constexpr std::uint8_t kVoteCast = 1u << 2;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

struct Grid {
  Eigen::Vector3d origin;
  double h;
  Eigen::Vector3i n;

  std::size_t count() const { return static_cast<std::size_t>(n.x()) * n.y() * n.z(); }
  std::size_t index(const int c[3]) const {
    return (static_cast<std::size_t>(c[2]) * n.y() + static_cast<std::size_t>(c[1])) * n.x() +
           static_cast<std::size_t>(c[0]);
  }
  std::size_t stride(int axis) const {
    return axis == 0   ? 1
           : axis == 1 ? static_cast<std::size_t>(n.x())
                       : static_cast<std::size_t>(n.x()) * n.y();
  }
  Eigen::Vector3d position(std::size_t k) const {
    const auto x = static_cast<double>(k % n.x());
    k /= n.x();
    const auto y = static_cast<double>(k % n.y());
    const auto z = static_cast<double>(k / n.y());
    return origin + h * Eigen::Vector3d(x, y, z);
  }
  /// The node nearest `q`, clamped to the grid.
  std::size_t nearestNode(const Eigen::Vector3d& q) const {
    int c[3];
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::lround((q[a] - origin[a]) / h)), 0, n[a] - 1);
    return index(c);
  }
  /// The node range [first, last] whose coordinate along `axis` lies in [lo, hi] (empty: first > last).
  std::pair<int, int> range(int axis, double lo, double hi) const {
    // Clamped in floating point first: geometry far outside the grid must not overflow an int.
    const double top = n[axis];
    const auto first = static_cast<int>(std::clamp(std::ceil((lo - origin[axis]) / h), 0.0, top));
    const auto last = static_cast<int>(std::clamp(std::floor((hi - origin[axis]) / h), -1.0, top - 1.0));
    return {first, last};
  }
};

/// Step 1, the narrow band: exact distances (and the nearest triangle) for every node within the band of a
/// triangle. Per triangle only the nodes in a slab around its plane are visited, along its dominant normal
/// axis, so large oblique triangles cost their area, not their bounding box's volume.
void computeBand(const TriangleMesh& mesh, const Grid& g, std::vector<float>& dist,
                 std::vector<std::int32_t>& nearest) {
  const double band = kBandCells * g.h;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d& b = mesh.vertices[tri[1]];
    const Eigen::Vector3d& c = mesh.vertices[tri[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    int w = 0;
    normal.cwiseAbs().maxCoeff(&w);
    const int u = (w + 1) % 3;
    const int v = (w + 2) % 3;
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c).array() - band;
    const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c).array() + band;
    const auto [v0, v1] = g.range(v, lo[v], hi[v]);
    const double halfSlab = band * normal.norm() / std::abs(normal[w]);
    const Eigen::Vector3d unitNormal = normal.normalized();
    const Eigen::Vector2d q[3] = {{a[u], a[v]}, {b[u], b[v]}, {c[u], c[v]}};
    int c3[3];
    for (int iv = v0; iv <= v1; ++iv) {
      const double pv = g.origin[v] + iv * g.h;
      // Projecting onto (u, v) shortens distances, so the nodes of this row within the band lie
      // within the band of the part of the projected triangle between v = pv -+ band.
      double uMin = std::numeric_limits<double>::infinity();
      double uMax = -uMin;
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector2d& p0 = q[e];
        const Eigen::Vector2d& p1 = q[(e + 1) % 3];
        if (std::abs(p0.y() - pv) <= band) {
          uMin = std::min(uMin, p0.x());
          uMax = std::max(uMax, p0.x());
        }
        for (const double line : {pv - band, pv + band}) {
          if ((p0.y() - line) * (p1.y() - line) >= 0.0) continue;
          const double x = p0.x() + (line - p0.y()) / (p1.y() - p0.y()) * (p1.x() - p0.x());
          uMin = std::min(uMin, x);
          uMax = std::max(uMax, x);
        }
      }
      if (uMin > uMax) continue;
      const auto [u0, u1] = g.range(u, uMin - band, uMax + band);
      for (int iu = u0; iu <= u1; ++iu) {
        const double pu = g.origin[u] + iu * g.h;
        const double centre = a[w] - (normal[u] * (pu - a[u]) + normal[v] * (pv - a[v])) / normal[w];
        const auto [w0, w1] =
            g.range(w, std::max(centre - halfSlab, lo[w]), std::min(centre + halfSlab, hi[w]));
        c3[u] = iu;
        c3[v] = iv;
        for (int iw = w0; iw <= w1; ++iw) {
          c3[w] = iw;
          Eigen::Vector3d p;
          p[u] = pu;
          p[v] = pv;
          p[w] = g.origin[w] + iw * g.h;
          const std::size_t node = g.index(c3);
          // The distance to the plane bounds the distance to the triangle from below: skip the
          // exact test where it cannot win.
          if (std::abs(unitNormal.dot(p - a)) >= dist[node]) continue;
          const auto d = static_cast<float>(distanceToTriangle(p, a, b, c));
          if (d < dist[node]) {
            dist[node] = d;
            nearest[node] = static_cast<std::int32_t>(t);
          }
        }
      }
    }
  }
}

/// 2D orientation of (p, q, r) in the (u, v) plane, evaluated with the edge's end points in a fixed
/// order so that two triangles sharing the edge get exactly opposite values.
double edgeFunction(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                    bool& flipped) {
  flipped = (q.x() < p.x()) || (q.x() == p.x() && q.y() < p.y());
  const Eigen::Vector2d& s = flipped ? q : p;
  const Eigen::Vector2d& e = flipped ? p : q;
  const double o = (e.x() - s.x()) * (r.y() - s.y()) - (e.y() - s.y()) * (r.x() - s.x());
  return flipped ? -o : o;
}

struct Crossing {
  std::uint32_t line;
  float t;  ///< position along the line, in cells from the grid's origin
};

/// Step 2, inside/outside, first half: for grid lines along `axis`, where triangles cross them. Then per node
/// the parity of the crossings below it (a vote for "inside"), and a flag on each grid edge that a triangle
/// cuts.
void castRays(const TriangleMesh& mesh, const Grid& g, int axis, std::vector<std::uint8_t>& flags,
              std::vector<std::uint8_t>& votes) {
  const int u = (axis + 1) % 3;
  const int v = (axis + 2) % 3;
  const std::size_t lines = static_cast<std::size_t>(g.n[u]) * g.n[v];
  std::vector<Crossing> crossings;
  for (const auto& tri : mesh.triangles) {
    const Eigen::Vector3d* p3[3] = {&mesh.vertices[tri[0]], &mesh.vertices[tri[1]], &mesh.vertices[tri[2]]};
    Eigen::Vector2d p[3];
    for (int k = 0; k < 3; ++k) p[k] = Eigen::Vector2d((*p3[k])[u], (*p3[k])[v]);
    const double area = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    if (area == 0.0) continue;  // parallel to the lines: crosses none of them
    const double sigma = area > 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d normal = (*p3[1] - *p3[0]).cross(*p3[2] - *p3[0]);
    const auto [u0, u1] =
        g.range(u, std::min({p[0].x(), p[1].x(), p[2].x()}), std::max({p[0].x(), p[1].x(), p[2].x()}));
    const auto [v0, v1] =
        g.range(v, std::min({p[0].y(), p[1].y(), p[2].y()}), std::max({p[0].y(), p[1].y(), p[2].y()}));
    for (int iv = v0; iv <= v1; ++iv) {
      for (int iu = u0; iu <= u1; ++iu) {
        const Eigen::Vector2d r(g.origin[u] + iu * g.h, g.origin[v] + iv * g.h);
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k) {
          bool flipped = false;
          const double e = sigma * edgeFunction(p[k], p[(k + 1) % 3], r, flipped);
          // On a shared edge exactly one of the two triangles owns the point: the one lying to the
          // left of the edge's canonical direction.
          inside = e > 0.0 || (e == 0.0 && sigma * (flipped ? -1.0 : 1.0) > 0.0);
        }
        if (!inside) continue;
        const Eigen::Vector3d& a = *p3[0];
        const double x = a[axis] - (normal[u] * (r.x() - a[u]) + normal[v] * (r.y() - a[v])) / normal[axis];
        crossings.push_back({static_cast<std::uint32_t>(static_cast<std::size_t>(iv) * g.n[u] + iu),
                             static_cast<float>((x - g.origin[axis]) / g.h)});
      }
    }
  }

  // Bucket the crossings by line, then sort each line's crossings along it.
  std::vector<std::uint32_t> start(lines + 1, 0);
  for (const auto& c : crossings) ++start[c.line + 1];
  for (std::size_t l = 0; l < lines; ++l) start[l + 1] += start[l];
  std::vector<float> sorted(crossings.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& c : crossings) sorted[fill[c.line]++] = c.t;
  }
  crossings.clear();
  crossings.shrink_to_fit();

  const std::size_t step = g.stride(axis);
  const auto axisBit = static_cast<std::uint8_t>(1u << axis);
  int c3[3];
  for (int iv = 0; iv < g.n[v]; ++iv) {
    for (int iu = 0; iu < g.n[u]; ++iu) {
      const std::size_t line = static_cast<std::size_t>(iv) * g.n[u] + iu;
      float* first = sorted.data() + start[line];
      float* last = sorted.data() + start[line + 1];
      std::sort(first, last);
      c3[u] = iu;
      c3[v] = iv;
      c3[axis] = 0;
      std::size_t node = g.index(c3);
      // A line that crosses the surface an odd number of times in all cannot be right on both sides
      // of every crossing (an open sheet, a hole it slips through): it abstains.
      const bool votes_ = (last - first) % 2 == 0;
      unsigned parity = 0;
      for (int k = 0; k < g.n[axis]; ++k, node += step) {
        while (first != last && *first < static_cast<float>(k)) {
          parity ^= 1u;
          ++first;
        }
        if (votes_) votes[node] = static_cast<std::uint8_t>(votes[node] + parity + kVoteCast);
        if (first != last && *first < static_cast<float>(k + 1)) flags[node] |= axisBit;
      }
    }
  }
}

/// Step 2, inside/outside, second half, by regions: the nodes that no surface separates (connected by uncut
/// grid edges). A region is inside when the parities of the lines through its nodes mostly say so (the ray
/// stabbing vote of Nooruddin & Turk, "Simplification and repair of polygonal models using volumetric
/// techniques", 2003, pooled over the region), counting only lines that cross the surface an even number of
/// times: a single open sheet such as a floor, or a hole a line slips through, spoils a line's parity on one
/// side. Pooling makes a region's label independent of where the grid lines happen to fall. A region that
/// reaches the grid's border is open space unless its votes are overwhelming (90%: a solid that the grid's
/// box cuts through); there only the nodes that two lines agree on (and none contradicts) are inside. That
/// keeps the walls solid whose inside a hole joins to the open space (common in the shared Apartment), and
/// where it does not, the wall stays hollow and its faces become sheets (step 3) rather than the open space
/// becoming solid.
void labelNodes(const Grid& g, std::vector<std::uint8_t>& flags, const std::vector<std::uint8_t>& votes,
                std::vector<std::int32_t>& parent) {
  // Regions by union-find in one linear scan, over the uncut edges to the previous node along each
  // axis; a root is always the smallest index of its tree, so every parent precedes its child.
  const std::size_t count = flags.size();
  parent.resize(count);
  auto find = [&parent](std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      const std::int32_t up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      parent[static_cast<std::size_t>(x)] = up;  // path halving
      x = up;
    }
    return x;
  };
  const std::size_t sy = g.stride(1);
  const std::size_t sz = g.stride(2);
  std::size_t k = 0;
  for (int z = 0; z < g.n.z(); ++z) {
    for (int y = 0; y < g.n.y(); ++y) {
      for (int x = 0; x < g.n.x(); ++x, ++k) {
        auto root = static_cast<std::int32_t>(k);
        parent[k] = root;
        if (x > 0 && !(flags[k - 1] & 1u)) root = find(static_cast<std::int32_t>(k - 1));
        for (const auto& [ok, step, bit] : {std::tuple{y > 0, sy, 2u}, std::tuple{z > 0, sz, 4u}}) {
          if (!ok || (flags[k - step] & bit)) continue;
          const std::int32_t other = find(static_cast<std::int32_t>(k - step));
          if (other == root) continue;
          parent[static_cast<std::size_t>(std::max(root, other))] = std::min(root, other);
          root = std::min(root, other);
        }
        parent[k] = root;
      }
    }
  }
  // Number the regions in index order (a node's parent precedes it, so it is numbered already) and
  // pool their votes. Region ids are stored as -(id + 1).
  std::vector<std::uint64_t> inside, cast;
  std::vector<std::uint8_t> border;
  for (k = 0; k < count; ++k) {
    std::size_t id = 0;
    if (parent[k] == static_cast<std::int32_t>(k)) {
      id = inside.size();
      inside.push_back(0);
      cast.push_back(0);
      border.push_back(0);
    } else {
      id = static_cast<std::size_t>(-parent[static_cast<std::size_t>(parent[k])] - 1);
    }
    parent[k] = -static_cast<std::int32_t>(id) - 1;
    inside[id] += votes[k] & 3u;
    cast[id] += votes[k] >> 2;
  }
  auto regionOf = [&](std::size_t node) { return static_cast<std::size_t>(-parent[node] - 1); };
  for (int z = 0; z < g.n.z(); ++z)
    for (int y = 0; y < g.n.y(); ++y) {
      const bool face = z == 0 || y == 0 || z + 1 == g.n.z() || y + 1 == g.n.y();
      const std::size_t row = static_cast<std::size_t>(z) * sz + static_cast<std::size_t>(y) * sy;
      if (face) {
        for (int x = 0; x < g.n.x(); ++x) border[regionOf(row + static_cast<std::size_t>(x))] = 1;
      } else {
        border[regionOf(row)] = 1;
        border[regionOf(row + static_cast<std::size_t>(g.n.x()) - 1)] = 1;
      }
    }
  std::vector<std::uint8_t> verdict(inside.size());  // 0 outside, 1 inside, 2 node by node
  for (std::size_t r = 0; r < inside.size(); ++r) {
    const bool overwhelming = cast[r] > 0 && 10 * inside[r] >= 9 * cast[r];
    verdict[r] = border[r] ? (overwhelming ? 1 : 2) : (2 * inside[r] > cast[r] ? 1 : 0);
  }
  for (k = 0; k < count; ++k) {
    const std::uint8_t v = verdict[regionOf(k)];
    // Open space, perhaps joined to the inside of a wall through a hole: only nodes that two lines
    // agree are inside (and no line contradicts) are.
    const unsigned own = votes[k] & 3u;
    if (v == 1 || (v == 2 && own >= 2 && own == static_cast<unsigned>(votes[k] >> 2))) flags[k] |= kInsideBit;
  }
}

/// Step 4, the far field: squared grid distance from every node to the nearest band node, and which node that
/// is.
void transformFarField(const Grid& g, std::vector<float>& f, std::vector<std::int32_t>& nearest) {
  const int maxN = g.n.maxCoeff();
  std::vector<float> inF(static_cast<std::size_t>(maxN)), outF(static_cast<std::size_t>(maxN));
  std::vector<int> inSite(static_cast<std::size_t>(maxN)), outSite(static_cast<std::size_t>(maxN));
  std::vector<int> v;
  std::vector<double> z;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int w = (axis + 2) % 3;
    const std::size_t step = g.stride(axis);
    const int n = g.n[axis];
    int c3[3];
    for (int iw = 0; iw < g.n[w]; ++iw) {
      for (int iu = 0; iu < g.n[u]; ++iu) {
        c3[u] = iu;
        c3[w] = iw;
        c3[axis] = 0;
        const std::size_t first = g.index(c3);
        for (int k = 0; k < n; ++k) {
          inF[k] = f[first + k * step];
          inSite[k] = nearest[first + k * step];
        }
        squaredDistanceTransform1d(inF.data(), 1, outF.data(), 1, n, outSite.data(), v, z);
        for (int k = 0; k < n; ++k) {
          f[first + k * step] = outF[k];
          nearest[first + k * step] = outSite[k] < 0 ? -1 : inSite[outSite[k]];
        }
      }
    }
  }
}

/// The coarsest grid of cubic cells over [lower, upper] with at most maxNodes nodes (at least 3 a
/// side), centred on the box so that the slack from rounding is shared by both sides.
Grid chooseGrid(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper, std::size_t maxNodes) {
  const Eigen::Vector3d extent = upper - lower;
  double h = std::cbrt(extent.prod() / static_cast<double>(maxNodes));
  auto countFor = [&](double cell) { return ((extent / cell).array().ceil() + 1.0).max(3.0).eval(); };
  while (countFor(h).prod() > static_cast<double>(maxNodes)) h *= 1.01;
  const Eigen::Array3d n = countFor(h);
  return Grid{0.5 * (lower + upper) - 0.5 * h * (n - 1.0).matrix(), h, n.cast<int>().matrix()};
}

/// Step 3, sheets: marks the outside band nodes whose nearest surface has "outside" on both sides
/// (an open surface such as a floor plane, or a solid thinner than the grid resolves), where the
/// sign cannot tell that a robot crosses it. A band node lies at a sheet when the point mirrored
/// through its closest surface point, 1.5 cells beyond the surface, is outside too.
void markSheets(const TriangleMesh& mesh, const Grid& g, const std::vector<float>& dist,
                const std::vector<std::int32_t>& nearest, std::vector<std::uint8_t>& flags) {
  const auto band = static_cast<float>(kBandCells * g.h);
  const auto insideAt = [&](const Eigen::Vector3d& q) { return (flags[g.nearestNode(q)] & kInsideBit) != 0; };
  for (std::size_t k = 0; k < g.count(); ++k) {
    if (!(dist[k] <= band) || (flags[k] & kInsideBit)) continue;
    const auto& tri = mesh.triangles[static_cast<std::size_t>(nearest[k])];
    const Eigen::Vector3d& a = mesh.vertices[tri[0]];
    const Eigen::Vector3d& b = mesh.vertices[tri[1]];
    const Eigen::Vector3d& c = mesh.vertices[tri[2]];
    const Eigen::Vector3d p = g.position(k);
    const Eigen::Vector3d closest = closestPointOnTriangle(p, a, b, c);
    Eigen::Vector3d away = p - closest;
    const double length = away.norm();
    const bool onSurface = length < 1e-6 * g.h;
    away = onSurface ? Eigen::Vector3d((b - a).cross(c - a).normalized()) : Eigen::Vector3d(away / length);
    const bool sheet =
        !insideAt(closest - 1.5 * g.h * away) && (!onSurface || !insideAt(closest + 1.5 * g.h * away));
    if (sheet) flags[k] |= kSheetBit;
  }
}

/// What the steps found, per node, before it is combined into the field's values.
struct NodeFindings {
  std::vector<float> band;          ///< exact distance within the band, infinity beyond it
  std::vector<std::uint8_t> flags;  ///< kInsideBit, kSheetBit
  std::vector<float> far;           ///< squared grid distance to the nearest band node
  std::vector<std::int32_t> site;   ///< that band node, -1 when the grid has none
};

/// The signed value of node `k`: a band node its exact distance (less the skin at a sheet), a far
/// node the distance to its band node plus that node's value, and a node with no surface in the grid
/// the distance to the mesh's bounding box (a lower bound).
double nodeValue(const Grid& g, const NodeFindings& found, std::size_t k, double skin,
                 const Eigen::Vector3d& meshLo, const Eigen::Vector3d& meshHi) {
  const auto band = static_cast<float>(kBandCells * g.h);
  const auto outsideValue = [&](std::size_t j) {
    return (found.flags[j] & kSheetBit) ? found.band[j] - skin : static_cast<double>(found.band[j]);
  };
  const bool inside = (found.flags[k] & kInsideBit) != 0;
  if (found.band[k] <= band) return inside ? -found.band[k] : outsideValue(k);
  if (found.site[k] >= 0) {
    const auto q = static_cast<std::size_t>(found.site[k]);
    const double r = std::sqrt(static_cast<double>(found.far[k])) * g.h;
    return inside ? -(r + found.band[q]) : r + outsideValue(q);
  }
  const Eigen::Vector3d p = g.position(k);
  return (p - p.cwiseMax(meshLo).cwiseMin(meshHi)).norm();
}

}  // namespace

SignedDistanceField::SignedDistanceField(const TriangleMesh& input, const Eigen::Vector3d& lower,
                                         const Eigen::Vector3d& upper, std::size_t maxNodes,
                                         double sheetHalfThickness) {
  const auto started = std::chrono::steady_clock::now();
  if (input.empty()) throw std::invalid_argument("signed distance field: the mesh has no triangles");
  if (!lower.allFinite() || !upper.allFinite() || !(lower.array() < upper.array()).all())
    throw std::invalid_argument("signed distance field: the box is empty or not finite");
  if (maxNodes < 27) throw std::invalid_argument("signed distance field: maxNodes must be at least 27");

  const Eigen::Vector3d meshLo = input.boundsMin();
  const Eigen::Vector3d meshHi = input.boundsMax();
  const TriangleMesh mesh = weldMesh(input, 1e-9 * std::max(1.0, (meshHi - meshLo).norm()));
  const Grid g = chooseGrid(lower, upper, maxNodes);
  origin_ = g.origin;
  cell_ = g.h;
  dims_ = g.n;
  const std::size_t count = g.count();

  NodeFindings found{std::vector<float>(count, kInfinity), std::vector<std::uint8_t>(count, 0), {}, {}};
  std::vector<std::int32_t> nearest(count, -1);
  computeBand(mesh, g, found.band, nearest);
  {
    std::vector<std::uint8_t> votes(count, 0);
    for (int axis = 0; axis < 3; ++axis) castRays(mesh, g, axis, found.flags, votes);
    std::vector<std::int32_t> label;
    labelNodes(g, found.flags, votes, label);
  }
  const double skin = std::clamp(sheetHalfThickness, 0.0, kMaxSkinCells * g.h);
  if (skin > 0.0) markSheets(mesh, g, found.band, nearest, found.flags);

  const auto band = static_cast<float>(kBandCells * g.h);
  found.far.resize(count);
  found.site = std::move(nearest);  // the nearest triangles are not needed any more
  for (std::size_t k = 0; k < count; ++k) {
    const bool seed = found.band[k] <= band;
    found.far[k] = seed ? 0.0f : kInfinity;
    found.site[k] = seed ? static_cast<std::int32_t>(k) : -1;
  }
  transformFarField(g, found.far, found.site);

  quantum_ = g.h / 64.0;
  // A band node holds its exact distance, lowered at a sheet; a far node r + v holds more than the
  // band's width unless its band node's v was lowered, and then less than its own distance, which is
  // beyond the band. So a value a quantum below the band's width overstates by its rounding alone.
  exactBelow_ = static_cast<std::int16_t>(std::floor(kBandCells * 64.0) - 1.0);
  nearSurfaceError_ = (kHalfDiagonalCells + kRoundingCells) * cell_;
  // A far node q at distance d from its nearest surface point s: the node nearest the point z of
  // segment qs at rho from s is within half a diagonal of z, so at most rho + halfDiagonal from the
  // surface, a band node when that is within the band; q's nearest band node is then at most
  // d - rho + halfDiagonal away, and q's value (that distance plus the band node's, at most the band)
  // at most d + farField. rho stays a little inside the band, for rounding.
  const double rho = kBandCells - kHalfDiagonalCells - 1.0 / 128.0;
  const double farField = kHalfDiagonalCells - rho + kBandCells;
  readingError_ = farField * cell_ + nearSurfaceError_;
  values_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double v = nodeValue(g, found, k, skin, meshLo, meshHi);
    values_[k] = static_cast<std::int16_t>(std::lround(std::clamp(v / quantum_, -32767.0, 32767.0)));
  }
  slopes_ = FieldSlopeMap(values_, dims_, quantum_, cell_);
  buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

double SignedDistanceField::distance(const Eigen::Vector3d& p) const {
  return atGrid((p - origin_) / cell_);
}

double SignedDistanceField::largestPenetration(const Eigen::Isometry3d& pose,
                                               const std::vector<Eigen::Vector3d>& points) const {
  std::size_t deepest = 0;
  return largestPenetration(pose, points, std::numeric_limits<double>::infinity(), deepest);
}

double SignedDistanceField::largestPenetration(const Eigen::Isometry3d& pose,
                                               const std::vector<Eigen::Vector3d>& points, double ceiling,
                                               std::size_t& deepest) const {
  // grid(pose * p) = (R p + t - origin) / cell
  const Eigen::Matrix3d r = pose.linear() / cell_;
  const Eigen::Vector3d t = (pose.translation() - origin_) / cell_;
  double worst = -std::numeric_limits<double>::infinity();
  std::size_t worstIndex = deepest;
  const auto read = [&](std::size_t i) {
    const double depth = -atGrid(r * points[i] + t);
    if (depth > worst) {  // false for NaN: a point on no finite position is skipped
      worst = depth;
      worstIndex = i;
    }
  };
  const std::size_t first = deepest;
  if (first < points.size()) read(first);
  for (std::size_t i = 0; i < points.size() && !(worst > ceiling); ++i)
    if (i != first) read(i);
  deepest = worstIndex;
  return worst;
}

double SignedDistanceField::largestPenetration(const Eigen::Isometry3d& pose, const PointCover& cover,
                                               double ceiling, std::size_t& deepest) const {
  const std::vector<Eigen::Vector3d>& points = cover.points();
  if (!pose.matrix().allFinite()) return largestPenetration(pose, points, ceiling, deepest);
  const Eigen::Matrix3d r = pose.linear() / cell_;
  const Eigen::Vector3d t = (pose.translation() - origin_) / cell_;
  double worst = -std::numeric_limits<double>::infinity();
  std::size_t worstIndex = deepest;
  const auto readAt = [&](std::size_t i, const Eigen::Vector3d& g) {
    const double depth = -atGrid(g);
    if (depth > worst) {
      worst = depth;
      worstIndex = i;
    }
    return depth;
  };
  const std::size_t first = deepest;
  const double firstDepth = first < points.size() ? readAt(first, r * points[first] + t) : 0.0;

  // The balls that might hold a point deeper than `worst`: (bound on their depth, ball), deepest first.
  // Reused per thread, so that a query allocates nothing.
  thread_local std::vector<std::pair<double, std::size_t>> open;
  open.clear();
  const std::vector<PointCover::Ball>& balls = cover.balls();
  for (std::size_t k = 0; k < balls.size() && !(worst > ceiling); ++k) {
    const Eigen::Vector3d g = r * points[k] + t;
    const double depth = k == first ? firstDepth : readAt(k, g);
    const PointCover::Ball& ball = balls[k];
    if (ball.begin == ball.end) continue;
    // The slack covers the rounding of the reads, far below the field's 64th of a cell. A bound that
    // is not a number (a pose too far out to transform) reads the ball.
    const double bound =
        depth + slopeAroundGrid(g, ball.radius) * ball.radius * (1.0 + 1e-9) + 1e-9 * (cell_ + std::abs(depth));
    open.emplace_back(std::isnan(bound) ? std::numeric_limits<double>::infinity() : bound, k);
  }
  std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [bound, k] : open) {
    if (worst > ceiling || !(bound > worst)) break;
    for (std::size_t i = balls[k].begin; i < balls[k].end && !(worst > ceiling); ++i)
      if (i != first) readAt(i, r * points[i] + t);
  }
  deepest = worstIndex;
  return worst;
}

double SignedDistanceField::readingErrorAt(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d g = (p - origin_) / cell_;
  if (!g.allFinite()) return readingError_;
  double outside2, error;
  interpolateClamped(g, outside2, error);
  return error;
}

bool SignedDistanceField::provesClearance(const Eigen::Isometry3d& pose, const PointCover& cover,
                                          double spread, double clearance, std::size_t& hint) const {
  const std::vector<Eigen::Vector3d>& points = cover.points();
  if (points.empty() || !pose.matrix().allFinite() || !(spread >= 0.0) || !(clearance >= 0.0)) return false;
  const Eigen::Matrix3d r = pose.linear() / cell_;
  const Eigen::Vector3d t = (pose.translation() - origin_) / cell_;
  // A point x within `spread` of a read point p is at least d(p) - spread from the surface (the distance
  // is 1-Lipschitz); for a ball's points, at least that less the ball's radius from its center. Beyond
  // the grid, d(p) is at least d at p's nearest point of the grid's box (the box holds the surface it
  // bounds, and projecting onto it brings no point closer to that surface), and at least p's distance
  // to the box; in the grid, d(p) >= reading - readingErrorAt(p).
  const double need = clearance + spread;
  const auto clears = [&](const Eigen::Vector3d& g, double more) {
    if (!g.allFinite()) return false;
    double outside2, error;
    const double atBox = interpolateClamped(g, outside2, error) - error;
    return std::max(atBox, std::sqrt(outside2) * cell_) > need + more;
  };
  if (hint < points.size() && !clears(r * points[hint] + t, 0.0)) return false;
  const std::vector<PointCover::Ball>& balls = cover.balls();
  for (std::size_t k = 0; k < balls.size(); ++k) {
    const Eigen::Vector3d g = r * points[k] + t;
    if (clears(g, balls[k].radius)) continue;
    if (!clears(g, 0.0)) {
      hint = k;
      return false;
    }
    for (std::size_t i = balls[k].begin; i < balls[k].end; ++i)
      if (!clears(r * points[i] + t, 0.0)) {
        hint = i;
        return false;
      }
  }
  return true;
}

double SignedDistanceField::slopeBound(const Eigen::Vector3d& center, double radius) const {
  return slopeAroundGrid((center - origin_) / cell_, radius);
}

double SignedDistanceField::slopeAroundGrid(const Eigen::Vector3d& g, double radius) const {
  const Eigen::Vector3d reach = Eigen::Vector3d::Constant(radius / cell_);
  return slopes_.over(g - reach, g + reach);
}

double SignedDistanceField::atGrid(const Eigen::Vector3d& g) const {
  if (!g.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  double outside2;
  const double value = interpolateClamped(g, outside2);
  return outside2 > 0.0 ? value + std::sqrt(outside2) * cell_ : value;
}

const std::int16_t* SignedDistanceField::clampedCell(const Eigen::Vector3d& g, double& outside2,
                                                     double (&f)[3]) const {
  outside2 = 0.0;
  int i[3];
  for (int a = 0; a < 3; ++a) {
    const double hi = dims_[a] - 1;
    double x = g[a];
    if (x < 0.0) {
      outside2 += x * x;
      x = 0.0;
    } else if (x > hi) {
      outside2 += (x - hi) * (x - hi);
      x = hi;
    }
    i[a] = std::min(static_cast<int>(x), dims_[a] - 2);
    f[a] = x - i[a];
  }
  return values_.data() + index(i[0], i[1], i[2]);
}

double SignedDistanceField::trilinear(const std::int16_t* c, const double (&f)[3]) const {
  const std::size_t sy = static_cast<std::size_t>(dims_.x());
  const std::size_t sz = sy * static_cast<std::size_t>(dims_.y());
  const double c00 = c[0] + f[0] * (c[1] - c[0]);
  const double c10 = c[sy] + f[0] * (c[sy + 1] - c[sy]);
  const double c01 = c[sz] + f[0] * (c[sz + 1] - c[sz]);
  const double c11 = c[sz + sy] + f[0] * (c[sz + sy + 1] - c[sz + sy]);
  const double c0 = c00 + f[1] * (c10 - c00);
  const double c1 = c01 + f[1] * (c11 - c01);
  return (c0 + f[2] * (c1 - c0)) * quantum_;
}

double SignedDistanceField::interpolateClamped(const Eigen::Vector3d& g, double& outside2) const {
  double f[3];
  return trilinear(clampedCell(g, outside2, f), f);
}

double SignedDistanceField::interpolateClamped(const Eigen::Vector3d& g, double& outside2,
                                               double& error) const {
  double f[3];
  const std::int16_t* c = clampedCell(g, outside2, f);
  const std::size_t sy = static_cast<std::size_t>(dims_.x());
  const std::size_t sz = sy * static_cast<std::size_t>(dims_.y());
  const std::int16_t highest =
      std::max({c[0], c[1], c[sy], c[sy + 1], c[sz], c[sz + 1], c[sz + sy], c[sz + sy + 1]});
  error = highest < exactBelow_ ? nearSurfaceError_ : readingError_;
  return trilinear(c, f);
}

}  // namespace rmpd
