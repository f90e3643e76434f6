#include "analysis/neighbor_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace packsim {

namespace {

using Eigen::Vector3d;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Cells per point at most: bounds memory when a few outliers stretch the bounding box.
constexpr double kMaxCellsPerPoint = 8.0;
// The first, density-probing grid holds about this many points per cell of the bounding box.
constexpr double kProbePointsPerCell = 2.0;
// First search radius, as a multiple of the radius of the sphere that holds typical_k points
// at the occupied-cell density. FCC, k = 14: 1.6 d, between the 14th neighbour (1.41 d) and
// the next shell (1.73 d). Too small costs a second search, too large costs candidates.
constexpr double kGuessMargin = 1.2;
// The fast path scans the cells within this many cells of the point's own, and the cell edge
// is the first radius over it (a hair more), so that block reaches the first radius. 2 (a
// 5 x 5 x 5 block, ~90 candidates on FCC) measured ~12 % faster than 1 (3 x 3 x 3, ~156).
constexpr int kBlockHalfWidth = 2;
// Candidates per chunk of the vectorised distance loop.
constexpr int kChunk = 32;
// A failed search is repeated with the radius grown by this factor.
constexpr double kRadiusGrowth = 1.5;
// No cell edge or first radius is shorter: squared distances underflow below ~1e-154 m anyway.
// Without it, points within ~1e-100 m of each other made the density estimate's cube of a
// length underflow to 0, and a cell or radius of 0 never grows (found by fuzz_dump: a hang).
constexpr double kMinLengthM = 1e-150;

struct Dims {
  int n[3];
  double cells;  // product, as double: no overflow for tiny cells
};

Dims dims_for(const Vector3d& extent, double cell) {
  Dims d{};
  d.cells = 1;
  for (int a = 0; a < 3; ++a) {
    const double count = std::max(1.0, std::ceil(extent[a] / cell));
    d.n[a] = static_cast<int>(std::min(count, 1e9));
    d.cells *= count;
  }
  return d;
}

// The k best (squared distance, index) pairs seen so far, ascending; ties by index.
struct Best {
  int k;
  int count = 0;
  int* index;
  double* dist2;
  int* slot;
  bool full() const { return count == k; }
  static bool less(double da, int ia, double db, int ib) {
    return da < db || (da == db && ia < ib);
  }
  void offer(double d2, int id, int s) {
    if (full() && !less(d2, id, dist2[k - 1], index[k - 1])) return;
    int pos = full() ? k - 1 : count++;
    while (pos > 0 && less(d2, id, dist2[pos - 1], index[pos - 1])) {
      dist2[pos] = dist2[pos - 1];
      index[pos] = index[pos - 1];
      slot[pos] = slot[pos - 1];
      --pos;
    }
    dist2[pos] = d2;
    index[pos] = id;
    slot[pos] = s;
  }
};

}  // namespace

int NeighborGrid::cell_coord(double x, int axis) const {
  // Clamp, then truncate (= floor for c >= 0): std::floor is a library call on baseline
  // x86-64, and this runs ~100 times per query. NaN lands in cell 0.
  const double c = (x - lo_m_[axis]) * inv_cell_;
  if (!(c > 0)) return 0;
  if (c >= n_[axis] - 1) return n_[axis] - 1;
  return static_cast<int>(c);
}

NeighborGrid::NeighborGrid(const std::vector<Vector3d>& points_m, int typical_k) {
  const int count = static_cast<int>(points_m.size());
  if (count == 0) {
    start_.assign(2, 0);
    return;
  }
  Vector3d lo = points_m.front(), hi = points_m.front();
  for (const Vector3d& p : points_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo_m_ = lo;
  const Vector3d extent = hi - lo;
  const double longest = extent.maxCoeff() > 0 ? extent.maxCoeff() : 1.0;
  const double max_cells = kMaxCellsPerPoint * count + 27;
  // A sphere of this radius around any point holds every point.
  whole_dist2_m2_ = extent.squaredNorm() * (1 + 1e-6) + 1e-12 * longest * longest;

  // Smallest cell edge the memory cap allows, for this bounding box.
  auto capped = [&](double cell) {
    if (!(cell >= kMinLengthM)) cell = kMinLengthM;
    while (dims_for(extent, cell).cells > max_cells) cell *= 1.25;
    return cell;
  };

  // Probe: count the occupied cells of a coarse grid, so the density is that of the region
  // the points fill, not of their bounding box (a tetrahedron fills a sixth of its box).
  double volume = 1;
  for (int a = 0; a < 3; ++a) volume *= std::max(extent[a], 1e-6 * longest);
  double cell = capped(std::cbrt(kProbePointsPerCell * volume / count));
  {
    cell_m_ = cell;
    inv_cell_ = 1.0 / cell;
    const Dims probe = dims_for(extent, cell);
    std::copy(probe.n, probe.n + 3, n_);
    std::vector<uint8_t> occupied(static_cast<size_t>(probe.cells), 0);
    int64_t occupied_cells = 0;
    for (const Vector3d& p : points_m) {
      const size_t c =
          (static_cast<size_t>(cell_coord(p.x(), 0)) * n_[1] + cell_coord(p.y(), 1)) * n_[2] +
          cell_coord(p.z(), 2);
      occupied_cells += !occupied[c];
      occupied[c] = 1;
    }
    const double density = count / (static_cast<double>(occupied_cells) * cell * cell * cell);
    const double guess = std::max(
        kMinLengthM, kGuessMargin * std::cbrt(3.0 * std::max(1, typical_k) / (4 * M_PI * density)));
    guess_dist2_m2_ = guess * guess;
    cell = capped(guess / kBlockHalfWidth * (1 + 1e-6));
  }

  // The grid: points sorted into cells (counting sort), cells z-fastest so a column of cells
  // (x, y, z0..z1) is one contiguous run of slots.
  cell_m_ = cell;
  inv_cell_ = 1.0 / cell;
  const Dims dims = dims_for(extent, cell);
  std::copy(dims.n, dims.n + 3, n_);
  const size_t cells = static_cast<size_t>(dims.cells);
  // No scratch arrays (fresh pages are costly): the cell index is recomputed, and start_
  // serves as the fill cursor, then is shifted back.
  auto cell_index = [&](const Vector3d& p) {
    return (static_cast<size_t>(cell_coord(p.x(), 0)) * n_[1] + cell_coord(p.y(), 1)) * n_[2] +
           cell_coord(p.z(), 2);
  };
  start_.assign(cells + 1, 0);
  for (const Vector3d& p : points_m) ++start_[cell_index(p) + 1];
  for (size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  for (auto* v : {&x_m_, &y_m_, &z_m_}) v->resize(count);
  id_.resize(count);
  slot_.resize(count);
  for (int i = 0; i < count; ++i) {
    const Vector3d& p = points_m[i];
    const int s = start_[cell_index(p)]++;
    x_m_[s] = p.x();
    y_m_[s] = p.y();
    z_m_[s] = p.z();
    id_[s] = i;
    slot_[i] = s;
  }
  // start_[c] now holds the end of cell c, the start of c + 1.
  for (size_t c = cells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

int NeighborGrid::nearest_of(int i, int k, int* indices, double* dist2_m2,
                             Vector3d* deltas_m) const {
  const int count = size();
  k = std::min(k, count - 1);
  if (k <= 0) return 0;
  constexpr int kMaxK = 64;
  int slots_buffer[kMaxK];
  std::vector<int> slots_heap;
  int* slots = slots_buffer;
  if (k > kMaxK) {
    slots_heap.resize(k);
    slots = slots_heap.data();
  }
  Best best{k, 0, indices, dist2_m2, slots};
  const int self = slot_[i];
  const Vector3d p(x_m_[self], y_m_[self], z_m_[self]);
  // Widening that keeps rounding in cell bounds and in the cell assignment from excluding a
  // point on the sphere: far above round-off for coordinates up to ~1e6 cells from the origin.
  const double slack = 1e-9 * cell_m_;

  // Scans every cell that meets the sphere of squared radius `limit` around p, column by
  // column, tightening `limit` to the k-th best distance as soon as k are held. Afterwards
  // `best` holds the k nearest exactly if it is full: every point not offered is farther
  // than the final limit.
  double limit = 0;
  auto scan_sphere = [&]() {
    const double r = std::sqrt(limit) + slack;
    const int x0 = cell_coord(p.x() - r, 0), x1 = cell_coord(p.x() + r, 0);
    for (int x = x0; x <= x1; ++x) {
      const double cx_lo = lo_m_.x() + x * cell_m_ - slack, cx_hi = cx_lo + cell_m_ + 2 * slack;
      const double dx = std::max({0.0, cx_lo - p.x(), p.x() - cx_hi});
      const double rest_x = limit - dx * dx;
      if (rest_x < 0) continue;
      const double ry = std::sqrt(rest_x) + slack;
      const int y0 = cell_coord(p.y() - ry, 1), y1 = cell_coord(p.y() + ry, 1);
      for (int y = y0; y <= y1; ++y) {
        const double cy_lo = lo_m_.y() + y * cell_m_ - slack, cy_hi = cy_lo + cell_m_ + 2 * slack;
        const double dy = std::max({0.0, cy_lo - p.y(), p.y() - cy_hi});
        const double rest_xy = limit - dx * dx - dy * dy;
        if (rest_xy < 0) continue;
        const double rz = std::sqrt(rest_xy) + slack;
        const size_t base = (static_cast<size_t>(x) * n_[1] + y) * n_[2];
        const int s_end = start_[base + cell_coord(p.z() + rz, 2) + 1];
        for (int s = start_[base + cell_coord(p.z() - rz, 2)]; s < s_end; ++s) {
          const double d2 = dist2(s, p);
          if (d2 > limit) continue;
          const int id = id_[s];
          if (id == i) continue;
          best.offer(d2, id, s);
          if (best.full()) limit = std::min(limit, best.dist2[k - 1]);
        }
      }
    }
  };

  // Fast path: the block of cells around p reaches kBlockHalfWidth cell edges (>= the first
  // radius) from p, so k points within that radius are the k nearest. Distances are computed
  // a chunk at a time (a loop the compiler vectorises); those within the radius are appended
  // without a branch (which one is unpredictable), then sorted. Too many (a dense clump)
  // goes the slow way.
  bool done = false;
  {
    constexpr int kCollect = 256;
    struct Near {
      double d2;
      int slot;
    };
    Near near[kCollect + kChunk];
    int m = 0;
    const double reach = kBlockHalfWidth * cell_m_ - slack;
    const double radius2 = std::min(guess_dist2_m2_, reach * reach);
    const int c[3] = {cell_coord(p.x(), 0), cell_coord(p.y(), 1), cell_coord(p.z(), 2)};
    const int b = kBlockHalfWidth;
    const int z0 = std::max(c[2] - b, 0), z1 = std::min(c[2] + b, n_[2] - 1);
    double d2[kChunk];
    for (int x = std::max(c[0] - b, 0); x <= std::min(c[0] + b, n_[0] - 1) && m < kCollect; ++x)
      for (int y = std::max(c[1] - b, 0); y <= std::min(c[1] + b, n_[1] - 1) && m < kCollect; ++y) {
        const size_t base = (static_cast<size_t>(x) * n_[1] + y) * n_[2];
        const int s_end = start_[base + z1 + 1];
        for (int s0 = start_[base + z0]; s0 < s_end && m < kCollect; s0 += kChunk) {
          const int n = std::min(kChunk, s_end - s0);
          for (int j = 0; j < n; ++j) d2[j] = dist2(s0 + j, p);
          for (int j = 0; j < n; ++j) {
            near[m] = Near{d2[j], s0 + j};
            m += (d2[j] <= radius2) & (s0 + j != self);
          }
        }
      }
    if (m < kCollect && m >= k) {
      // Insertion sort of the few (~1.3 k) held, by (distance, index), in one array.
      struct Ranked {
        double d2;
        int id, slot;
      };
      Ranked ranked[kCollect];
      for (int j = 0; j < m; ++j) {
        const Ranked r{near[j].d2, id_[near[j].slot], near[j].slot};
        int pos = j;
        while (pos > 0 && Best::less(r.d2, r.id, ranked[pos - 1].d2, ranked[pos - 1].id)) {
          ranked[pos] = ranked[pos - 1];
          --pos;
        }
        ranked[pos] = r;
      }
      for (int j = 0; j < k; ++j) {
        dist2_m2[j] = ranked[j].d2;
        indices[j] = ranked[j].id;
        slots[j] = ranked[j].slot;
      }
      best.count = k;
      done = true;
    }
  }

  // Otherwise start from the first radius and widen until k points are inside; a radius
  // that covers the bounding box cannot fail.
  for (double radius2 = guess_dist2_m2_; !done; radius2 *= kRadiusGrowth * kRadiusGrowth) {
    best.count = 0;
    limit = std::min(radius2, whole_dist2_m2_);
    scan_sphere();
    done = best.full() || radius2 >= whole_dist2_m2_;
  }

  if (deltas_m)
    for (int j = 0; j < best.count; ++j)
      deltas_m[j] = Vector3d(x_m_[slots[j]], y_m_[slots[j]], z_m_[slots[j]]) - p;
  return best.count;
}

}  // namespace packsim
