#include "analysis/ideal_lattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <Eigen/Dense>
#include <nanoflann.hpp>

#include "geometry/crystal_orientation.h"
#include "geometry/table1.h"

namespace packsim {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::Vector3i;

// Nodes touching a wall sit at exactly half a spacing from it; round-off in the rotation
// and the anchor moves them by ~1e-15 spacing, so they are kept with this slack (in sizes).
constexpr double kWallSlack = 1e-9;
// Heights closer than this (in spacings) are one horizontal layer. Round-off is ~1e-15;
// distinct heights are >= 0.5 spacing apart in the planar cases and, for the rows of tetra3
// and tetra5, still ~5e-4 spacing apart at 1e6 nodes.
constexpr double kLayerTolerance = 1e-6;

// A lattice as integer coordinates: site(q) = anchor + basis * q for q in Z^3, keeping only
// q with h + k + l even when `even_sum` (FCC in its cubic frame; the simple-cubic lattice
// takes every q). One description for both shapes, so spheres and cubes share one path.
struct LatticeSpec {
  Vector3d anchor_m;
  Matrix3d basis_m;  // columns: the integer steps, in the container frame
  bool even_sum = false;
  std::vector<Vector3i> neighbour_steps;  // q offsets of the nearest neighbours
  double spacing_m = 0;
  std::array<Vector3d, 3> walls;  // inward unit normals; the walls pass through the apex (origin)
};

std::vector<Vector3i> fcc_neighbour_steps() {
  std::vector<Vector3i> out;  // the 12 <110> vectors: two coordinates +-1, one 0
  for (int zero = 0; zero < 3; ++zero)
    for (int a : {1, -1})
      for (int b : {1, -1}) {
        Vector3i v = Vector3i::Zero();
        v[(zero + 1) % 3] = a;
        v[(zero + 2) % 3] = b;
        out.push_back(v);
      }
  return out;
}

std::vector<Vector3i> simple_cubic_neighbour_steps() {
  std::vector<Vector3i> out;  // the 6 <100> vectors
  for (int axis = 0; axis < 3; ++axis)
    for (int s : {1, -1}) {
      Vector3i v = Vector3i::Zero();
      v[axis] = s;
      out.push_back(v);
    }
  return out;
}

// The point at distance `clearance_m` from all three walls (planes through the origin).
Vector3d apex_anchor(const std::array<Vector3d, 3>& walls, double clearance_m) {
  Matrix3d n;
  for (int i = 0; i < 3; ++i) n.row(i) = walls[i].transpose();
  return n.fullPivLu().solve(Vector3d::Constant(clearance_m));
}

std::optional<LatticeSpec> lattice_spec(const ContainerSpec& container, ParticleShape shape,
                                        double size_m) {
  const ContainerKind kind = container.kind;
  const bool tetrahedron = kind == ContainerKind::Tetra1 || kind == ContainerKind::Tetra2 ||
                           kind == ContainerKind::Tetra3 || kind == ContainerKind::Tetra4 ||
                           kind == ContainerKind::Tetra5;
  LatticeSpec spec;
  spec.spacing_m = size_m;
  if (tetrahedron && shape == ParticleShape::Sphere) {
    const int number = 1 + static_cast<int>(kind) - static_cast<int>(ContainerKind::Tetra1);
    const Tetrahedron t = table1_tetrahedron(number, container.edge_m);
    const std::optional<Matrix3d> rotation = fcc_lattice_rotation(t);
    if (!rotation) return std::nullopt;  // every Table 1 row has one (crystal_orientation_test)
    spec.walls = inward_face_normals(t);
    // Cubic cell edge sqrt(2) d: the <110> steps (q with two entries +-1) have length d.
    spec.basis_m = *rotation * (size_m / std::sqrt(2.0));
    spec.even_sum = true;
    spec.neighbour_steps = fcc_neighbour_steps();
  } else if (kind == ContainerKind::Corner && shape == ParticleShape::Cube) {
    // The corner's walls are mutually perpendicular, so their inward normals are the cube
    // axes of a cube seated in it (and its edge directions).
    const Tetrahedron t = trirectangular_corner(container.edge_m);
    spec.walls = inward_face_normals(t);
    for (int i = 0; i < 3; ++i) spec.basis_m.col(i) = spec.walls[i] * size_m;
    spec.even_sum = false;
    spec.neighbour_steps = simple_cubic_neighbour_steps();
  } else {
    return std::nullopt;
  }
  spec.anchor_m = apex_anchor(spec.walls, size_m / 2);
  return spec;
}

// Pack q into one key; |q_i| < 2^20 holds any lattice that fits in memory.
std::int64_t pack(const Vector3i& q) {
  constexpr std::int64_t kOffset = 1 << 20;
  return ((q.x() + kOffset) << 42) | ((q.y() + kOffset) << 21) | (q.z() + kOffset);
}

// Every q whose site is at >= half a spacing from each wall and at height <= z_max_m.
// The allowed region is the cone of the shrunk walls (apex at the anchor) cut by the plane
// z = z_max: a tetrahedron in q space. Loop over the (h, k) of its bounding box and take the
// exact l interval of each column from the four linear constraints.
std::vector<Vector3i> enumerate_sites(const LatticeSpec& s, double z_max_m) {
  std::vector<Vector3i> out;
  const double size = s.spacing_m;
  const double z_room = (z_max_m - s.anchor_m.z()) / size;  // in sizes, above the anchor
  if (z_room < -kWallSlack) return out;

  // Constraints in q space, dimensionless: c_i . q >= -slack (walls), w . q <= z_room + slack.
  const Matrix3d basis = s.basis_m / size;
  std::array<Vector3d, 3> c;
  for (int i = 0; i < 3; ++i) c[i] = basis.transpose() * s.walls[i];
  const Vector3d w = basis.transpose() * Vector3d::UnitZ();

  // Corners of the q-space tetrahedron: the origin and where each edge of the cone (two
  // walls equal) meets the top plane.
  Vector3d lo = Vector3d::Zero(), hi = Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    Vector3d edge = c[(i + 1) % 3].cross(c[(i + 2) % 3]);
    if (edge.dot(c[i]) < 0) edge = -edge;
    const Vector3d corner = edge * (std::max(z_room, 0.0) / edge.dot(w));
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }

  // A generous slack for the interval ends; each candidate is tested exactly below.
  const double loose = 1e-6;
  const double kHuge = 1e9;
  for (long h = std::lround(std::floor(lo.x())) - 1; h <= std::lround(std::ceil(hi.x())) + 1; ++h) {
    for (long k = std::lround(std::floor(lo.y())) - 1; k <= std::lround(std::ceil(hi.y())) + 1; ++k) {
      double l_lo = lo.z() - 1, l_hi = hi.z() + 1;
      bool empty = false;
      auto bound = [&](const Vector3d& coeff, double rhs_min) {  // coeff . q >= rhs_min
        const double rest = coeff.x() * h + coeff.y() * k;
        if (std::abs(coeff.z()) < 1e-12) {
          if (rest < rhs_min - loose) empty = true;
        } else if (coeff.z() > 0) {
          l_lo = std::max(l_lo, std::max(-kHuge, (rhs_min - rest) / coeff.z()));
        } else {
          l_hi = std::min(l_hi, std::min(kHuge, (rhs_min - rest) / coeff.z()));
        }
      };
      for (const Vector3d& ci : c) bound(ci, -kWallSlack);
      bound(-w, -(z_room + kWallSlack));
      if (empty || l_lo > l_hi + loose) continue;
      long l = std::lround(std::ceil(l_lo - loose));
      const long l_end = std::lround(std::floor(l_hi + loose));
      if (s.even_sum && ((h + k + l) % 2 != 0)) ++l;
      for (; l <= l_end; l += s.even_sum ? 2 : 1) {
        const Vector3i q(static_cast<int>(h), static_cast<int>(k), static_cast<int>(l));
        const Vector3d p = s.anchor_m + s.basis_m * q.cast<double>();
        bool inside = p.z() <= z_max_m + kWallSlack * size;
        for (const Vector3d& n : s.walls) inside = inside && n.dot(p) >= (0.5 - kWallSlack) * size;
        if (inside) out.push_back(q);
      }
    }
  }
  return out;
}

// nanoflann adaptor over a vector of points.
struct PointCloud {
  const std::vector<Vector3d>& points;
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][static_cast<int>(dim)]; }
  template <class Bbox>
  bool kdtree_get_bbox(Bbox&) const { return false; }
};
using NodeTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>, PointCloud, 3,
                                        std::uint32_t>;

}  // namespace

std::optional<IdealLattice> ideal_lattice(const ContainerSpec& container, ParticleShape shape,
                                          double size_m, double z_max_m) {
  if (!(size_m > 0) || !std::isfinite(size_m))
    throw std::invalid_argument("ideal_lattice: size must be > 0 m (got " + std::to_string(size_m) + ")");
  if (!std::isfinite(z_max_m))
    throw std::invalid_argument("ideal_lattice: z_max must be finite (got " + std::to_string(z_max_m) + ")");
  const std::optional<LatticeSpec> spec = lattice_spec(container, shape, size_m);
  if (!spec) return std::nullopt;

  const std::vector<Vector3i> sites = enumerate_sites(*spec, z_max_m);
  const size_t n = sites.size();
  std::vector<Vector3d> position(n);
  for (size_t i = 0; i < n; ++i) position[i] = spec->anchor_m + spec->basis_m * sites[i].cast<double>();

  // Layers: walk the nodes by height; a node more than the tolerance above the lowest node
  // of the current layer opens the next one.
  std::vector<size_t> by_height(n);
  std::iota(by_height.begin(), by_height.end(), 0);
  std::sort(by_height.begin(), by_height.end(),
            [&](size_t a, size_t b) { return position[a].z() < position[b].z(); });
  std::vector<int> layer_of(n, 0);
  const double layer_tol_m = kLayerTolerance * spec->spacing_m;
  int current = 0;
  double layer_base_m = -std::numeric_limits<double>::infinity();
  for (size_t i : by_height) {
    if (position[i].z() > layer_base_m + layer_tol_m) {
      ++current;
      layer_base_m = position[i].z();
    }
    layer_of[i] = current;
  }

  // Order: layer, then x, then y. Coordinates are compared on a 1e-9-spacing grid so that
  // round-off does not decide the order of nodes with equal x.
  const double grid = 1e-9 * spec->spacing_m;
  auto key = [&](double v) { return std::llround(v / grid); };
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (layer_of[a] != layer_of[b]) return layer_of[a] < layer_of[b];
    const long long xa = key(position[a].x()), xb = key(position[b].x());
    if (xa != xb) return xa < xb;
    return key(position[a].y()) < key(position[b].y());
  });

  IdealLattice out;
  out.spacing_m = spec->spacing_m;
  out.nodes_m.reserve(n);
  out.layer.reserve(n);
  out.layer_size.assign(static_cast<size_t>(current), 0);
  std::unordered_map<std::int64_t, int> index_of;
  index_of.reserve(2 * n);
  for (size_t rank = 0; rank < n; ++rank) {
    const size_t i = order[rank];
    out.nodes_m.push_back(position[i]);
    out.layer.push_back(layer_of[i]);
    ++out.layer_size[static_cast<size_t>(layer_of[i] - 1)];
    index_of.emplace(pack(sites[i]), static_cast<int>(rank));
  }

  // Covering neighbours: nearest-neighbour sites in a higher layer, found by lattice step.
  out.above.resize(n);
  for (size_t rank = 0; rank < n; ++rank) {
    const Vector3i& q = sites[order[rank]];
    for (const Vector3i& step : spec->neighbour_steps) {
      const auto it = index_of.find(pack(q + step));
      if (it == index_of.end()) continue;
      if (out.layer[static_cast<size_t>(it->second)] > out.layer[rank]) out.above[rank].push_back(it->second);
    }
  }
  return out;
}

LatticeFit fit_lattice(const std::vector<Eigen::Vector3d>& positions_m, const IdealLattice& lattice,
                       double occupy_tolerance_d) {
  LatticeFit fit;
  const size_t n_particles = positions_m.size();
  const size_t n_nodes = lattice.nodes_m.size();
  fit.nearest_node.assign(n_particles, -1);
  fit.node_distance_d.assign(n_particles, std::numeric_limits<double>::infinity());
  if (n_particles == 0 || n_nodes == 0) return fit;

  // Nearest node of each particle.
  const PointCloud cloud{lattice.nodes_m};
  NodeTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  fit.occupant.assign(n_nodes, -1);
  int within_0_05 = 0, within_0_15 = 0;
  for (size_t i = 0; i < n_particles; ++i) {
    std::uint32_t node = 0;
    double dist_sq = 0;
    tree.knnSearch(positions_m[i].data(), 1, &node, &dist_sq);
    const double dist_d = std::sqrt(dist_sq) / lattice.spacing_m;
    fit.nearest_node[i] = static_cast<int>(node);
    fit.node_distance_d[i] = dist_d;
    if (dist_d <= 0.05) ++within_0_05;
    if (dist_d <= 0.15) ++within_0_15;
    if (dist_d <= occupy_tolerance_d) {
      if (fit.occupant[node] < 0) fit.occupant[node] = static_cast<int>(i);
      fit.top_layer = std::max(fit.top_layer, lattice.layer[node]);
    }
  }
  fit.fraction_within_0_05d = static_cast<double>(within_0_05) / n_particles;
  fit.fraction_within_0_15d = static_cast<double>(within_0_15) / n_particles;

  // Complete layers: count occupied nodes per layer, then the full ones from layer 1 up.
  std::vector<int> filled(lattice.layer_size.size(), 0);
  for (size_t j = 0; j < n_nodes; ++j)
    if (fit.occupant[j] >= 0) ++filled[static_cast<size_t>(lattice.layer[j] - 1)];
  while (fit.complete_layers < static_cast<int>(filled.size()) &&
         filled[static_cast<size_t>(fit.complete_layers)] ==
             lattice.layer_size[static_cast<size_t>(fit.complete_layers)])
    ++fit.complete_layers;

  // Vacancies: empty nodes below the top layer that a particle above covers.
  for (size_t j = 0; j < n_nodes; ++j) {
    if (fit.occupant[j] >= 0 || lattice.layer[j] >= fit.top_layer) continue;
    const std::vector<int>& cover = lattice.above[j];
    if (std::any_of(cover.begin(), cover.end(), [&](int a) { return fit.occupant[static_cast<size_t>(a)] >= 0; }))
      fit.vacant_nodes.push_back(static_cast<int>(j));
  }
  fit.vacancies = static_cast<int>(fit.vacant_nodes.size());
  fit.defect_percent = 100.0 * fit.vacancies / static_cast<double>(n_particles);
  return fit;
}

}  // namespace packsim
