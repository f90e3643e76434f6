#include "analysis/cube_alignment.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "analysis/neighbor_index.h"
#include "geometry/table1.h"

namespace packsim {

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using Eigen::Vector4d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
constexpr double kAlignedTight_deg = 5.0;
constexpr double kAlignedLoose_deg = 10.0;  // also the alignment test for positions
constexpr double kOnNode_edge = 0.1;        // "within 0.1 edge of a node" (issue 3)
constexpr double kLocalCutoff_edge = 1.5;   // face (1) and edge (sqrt 2) neighbours, not corners (sqrt 3)
constexpr int kAnchorCandidates = 64;

double dot4(const Quaterniond& a, const Quaterniond& b) { return a.coeffs().dot(b.coeffs()); }

// max over the 24 symmetries s of |w(q * s)| for a unit q. The 48 unit quaternions of the
// binary octahedral group are the permutations of (+-1,0,0,0), (+-1,+-1,0,0)/sqrt2 and
// (+-1,+-1,+-1,+-1)/2, and w(q * s) = <q, conj(s)>, so the maximum is the largest of |q|'s
// biggest component, its two biggest over sqrt 2 and the sum of all four over 2.
double max_symmetric_w(const Quaterniond& q) {
  const double c0 = std::abs(q.w()), c1 = std::abs(q.x()), c2 = std::abs(q.y()), c3 = std::abs(q.z());
  // The two largest of four without sorting: this runs once per orientation pair.
  const double hi01 = std::max(c0, c1), lo01 = std::min(c0, c1);
  const double hi23 = std::max(c2, c3), lo23 = std::min(c2, c3);
  const double first = std::max(hi01, hi23);
  const double second = hi01 >= hi23 ? std::max(lo01, hi23) : std::max(lo23, hi01);
  return std::max({first, (first + second) * std::sqrt(0.5), 0.5 * (c0 + c1 + c2 + c3)});
}

// Index of the symmetry s maximising |w(q * s)|, lowest index on ties.
int best_symmetry(const Quaterniond& q) {
  const std::vector<Quaterniond>& syms = cubic_symmetry_rotations();
  int best = 0;
  double best_w = -1;
  for (int k = 0; k < int(syms.size()); ++k) {
    const Quaterniond& s = syms[k];
    const double w = std::abs(q.w() * s.w() - q.vec().dot(s.vec()));
    if (w > best_w + 1e-15) {
      best_w = w;
      best = k;
    }
  }
  return best;
}

// Rotation angle of q: atan2 keeps full precision near 0, where acos(w) loses half the digits.
double rotation_angle_rad(const Quaterniond& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

// Sign-aligned quaternion mean of the members, each mapped to its equivalent closest to
// `reference`: the normalised sum is the chordal L2 mean, accurate for grains a few degrees wide.
Quaterniond mean_orientation(const Quaterniond& reference, const std::vector<Quaterniond>& q,
                             const std::vector<int>& members) {
  Vector4d sum = Vector4d::Zero();
  for (int i : members) sum += closest_cubic_equivalent(reference, q[i]).coeffs();
  Quaterniond mean;
  mean.coeffs() = sum.normalized();
  return mean;
}

// The fourth-order orientation tensor T_ijkl = sum over cubes and body axes of u_i u_j u_k u_l:
// sum_ia (u_ia . n)^4 = T n n n n for every n.
struct QuarticForm {
  std::array<double, 81> t{};
  double& at(int i, int j, int k, int l) { return t[((i * 3 + j) * 3 + k) * 3 + l]; }
  double at(int i, int j, int k, int l) const { return t[((i * 3 + j) * 3 + k) * 3 + l]; }

  // g_i = T_ijkl n_j n_k n_l (a quarter of the gradient); value = g . n.
  Vector3d contract3(const Vector3d& n) const {
    Vector3d g = Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l) g[i] += at(i, j, k, l) * n[j] * n[k] * n[l];
    return g;
  }
  double value(const Vector3d& n) const { return contract3(n).dot(n); }
};

// With sum_a c_a^2 = 1 for orthonormal axes, sum_a (35 c^4 - 30 c^2 + 3) = 35 sum_a c^4 - 21.
double p4_from_quartic_sum(double sum_c4, int n_cubes) { return (35.0 * sum_c4 / n_cubes - 21.0) / 14.0; }

// Higher-order power method for a convex quartic form on the sphere: n <- T n^3 / |T n^3|
// never decreases T n^4 (Kofidis & Regalia 2002). Converges linearly; 500 steps of 81
// multiply-adds cost nothing next to building T.
Vector3d refine_direction(const QuarticForm& form, Vector3d n) {
  for (int it = 0; it < 500; ++it) {
    const Vector3d g = form.contract3(n);
    if (g.norm() == 0) break;
    const Vector3d next = g.normalized();
    const bool converged = (next - n).norm() < 1e-13;
    n = next;
    if (converged) break;
  }
  return n;
}

// v minus its nearest integer vector: the offset from the nearest node in lattice units.
Vector3d wrap_to_cell(const Vector3d& v) {
  return v - Vector3d(std::round(v.x()), std::round(v.y()), std::round(v.z()));
}

// Node distance (edges) of every cube to the simple-cubic lattice of `frame` anchored at an
// aligned cube; see the header for the anchor rule.
std::vector<double> anchored_node_distances_edge(const std::vector<Vector3d>& centres_m,
                                                 const std::vector<bool>& aligned,
                                                 const Quaterniond& frame, double edge_m) {
  const int n = int(centres_m.size());
  const Matrix3d world_to_lattice = frame.toRotationMatrix().transpose();
  std::vector<Vector3d> x(n);  // centres in lattice coordinates, units of edges
  for (int i = 0; i < n; ++i) x[i] = world_to_lattice * centres_m[i] / edge_m;

  // Candidates: the lowest aligned cubes (index on ties); the lowest cube when none is aligned.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return centres_m[a].z() < centres_m[b].z(); });
  std::vector<int> aligned_idx, candidates;
  for (int i = 0; i < n; ++i)
    if (aligned[i]) aligned_idx.push_back(i);
  for (int i : order)
    if (aligned[i] && int(candidates.size()) < kAnchorCandidates) candidates.push_back(i);
  Vector3d origin;
  if (candidates.empty()) {
    origin = x[order[0]];
  } else {
    // Vote: the candidate whose lattice puts the most aligned cubes on a node.
    int best = candidates[0], best_count = -1;
    for (int c : candidates) {
      int count = 0;
      for (int i : aligned_idx) count += wrap_to_cell(x[i] - x[c]).norm() <= kOnNode_edge;
      if (count > best_count) {
        best_count = count;
        best = c;
      }
    }
    // Refine the translation by the mean offset of the cubes on that lattice: the anchor's
    // own displacement no longer biases every other distance.
    Vector3d offset = Vector3d::Zero();
    int on = 0;
    for (int i : aligned_idx) {
      const Vector3d d = wrap_to_cell(x[i] - x[best]);
      if (d.norm() <= kOnNode_edge) {
        offset += d;
        ++on;
      }
    }
    origin = x[best] + offset / std::max(on, 1);
  }
  std::vector<double> dist(n);
  for (int i = 0; i < n; ++i) dist[i] = wrap_to_cell(x[i] - origin).norm();
  return dist;
}

}  // namespace

const std::vector<Quaterniond>& cubic_symmetry_rotations() {
  // Every signed permutation matrix of determinant +1: 6 permutations x 8 sign patterns,
  // half of them proper. Built once; identity first (permutation (0,1,2), signs +).
  static const std::vector<Quaterniond> rotations = [] {
    std::vector<Quaterniond> out;
    std::array<int, 3> perm = {0, 1, 2};
    do {
      for (int signs = 0; signs < 8; ++signs) {
        Matrix3d m = Matrix3d::Zero();
        for (int r = 0; r < 3; ++r) m(r, perm[r]) = (signs >> r & 1) ? -1.0 : 1.0;
        if (m.determinant() < 0) continue;
        Quaterniond q(m);
        q.normalize();
        if (q.w() < 0) q.coeffs() = -q.coeffs();
        out.push_back(q);
      }
    } while (std::next_permutation(perm.begin(), perm.end()));
    assert(out.size() == 24);
    return out;
  }();
  return rotations;
}

Quaterniond closest_cubic_equivalent(const Quaterniond& reference, const Quaterniond& q) {
  const Quaterniond ref = reference.normalized(), qn = q.normalized();
  const int k = best_symmetry(ref.conjugate() * qn);
  Quaterniond out = qn * cubic_symmetry_rotations()[k];
  if (dot4(ref, out) < 0) out.coeffs() = -out.coeffs();
  return out;
}

double cubic_misorientation_rad(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond q = (a.normalized().conjugate() * b.normalized()).normalized();
  return rotation_angle_rad(q * cubic_symmetry_rotations()[best_symmetry(q)]);
}

std::vector<OrientationCluster> cluster_orientations(const std::vector<Quaterniond>& orientations,
                                                     double tolerance_rad) {
  const int n = int(orientations.size());
  std::vector<OrientationCluster> clusters;
  if (n == 0) return clusters;
  std::vector<Quaterniond> q(n), q_inv(n);
  for (int i = 0; i < n; ++i) {
    q[i] = orientations[i].normalized();
    q_inv[i] = q[i].conjugate();
  }
  // Within tolerance <=> max_s |w(a^-1 b s)| >= cos(tol / 2): no trig in the O(N^2) loops.
  const double cos_half_tol = std::cos(0.5 * tolerance_rad);
  auto within = [&](const Quaterniond& a_inv, const Quaterniond& b) {
    return max_symmetric_w(a_inv * b) >= cos_half_tol;
  };

  // Neighbour counts among the orientations still in the pool, kept up to date as grains
  // leave it, so the whole clustering costs O(N^2) pair tests however many grains there are.
  std::vector<int> count(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (within(q_inv[i], q[j])) {
        ++count[i];
        ++count[j];
      }
  std::vector<bool> in_pool(n, true);
  int pool = n;
  auto collect = [&](const Quaterniond& centre) {
    const Quaterniond centre_inv = centre.conjugate();
    std::vector<int> members;
    for (int j = 0; j < n; ++j)
      if (in_pool[j] && within(centre_inv, q[j])) members.push_back(j);
    return members;
  };

  while (pool > 0) {
    // Seed: the most-connected orientation left (lowest index on ties).
    int seed = -1;
    for (int i = 0; i < n; ++i)
      if (in_pool[i] && (seed < 0 || count[i] > count[seed])) seed = i;
    if (!clusters.empty() && count[seed] < 1) break;

    // Members around the seed, their mean, then members and mean once more around that
    // mean: a noisy seed at the rim of its grain would otherwise cut the grain in two.
    std::vector<int> members = collect(q[seed]);
    Quaterniond frame = mean_orientation(q[seed], q, members);
    std::vector<int> recollected = collect(frame);
    if (!recollected.empty()) {
      members = std::move(recollected);
      frame = mean_orientation(frame, q, members);
    }
    if (!clusters.empty() && members.size() < 2) break;

    // Remove the members from the pool and from the counts of those left.
    for (int k : members) in_pool[k] = false;
    pool -= int(members.size());
    for (int k : members)
      for (int j = 0; j < n; ++j)
        if (in_pool[j] && within(q_inv[k], q[j])) --count[j];
    clusters.push_back({frame, std::move(members)});
  }
  std::stable_sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.members.size() > b.members.size();
  });
  return clusters;
}

double cubatic_p4_along(const std::vector<Quaterniond>& orientations, const Vector3d& n) {
  if (orientations.empty()) return 0;
  const Vector3d u = n.normalized();
  double sum = 0;
  for (const Quaterniond& q : orientations) {
    const Matrix3d r = q.normalized().toRotationMatrix();
    for (int a = 0; a < 3; ++a) {
      const double c2 = std::pow(r.col(a).dot(u), 2);
      sum += 35 * c2 * c2 - 30 * c2 + 3;
    }
  }
  return sum / (14.0 * orientations.size());
}

CubaticOrder cubatic_order(const std::vector<Quaterniond>& orientations,
                           const std::vector<Vector3d>& start_directions) {
  CubaticOrder out;
  const int n = int(orientations.size());
  if (n == 0) return out;

  // Reduce the packing to its quartic form once.
  QuarticForm form;
  for (const Quaterniond& q : orientations) {
    const Matrix3d r = q.normalized().toRotationMatrix();
    for (int a = 0; a < 3; ++a) {
      const Vector3d u = r.col(a);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l) form.at(i, j, k, l) += u[i] * u[j] * u[k] * u[l];
    }
  }

  // Trial directions: the caller's starts and a Fibonacci grid on the upper half-sphere
  // (the form is even in n), ~4.5 deg apart.
  constexpr int kGrid = 2000;
  constexpr int kRefined = 8;
  std::vector<std::pair<double, Vector3d>> trials;
  trials.reserve(kGrid + start_directions.size());
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kGrid; ++k) {
    const double z = (k + 0.5) / kGrid, r = std::sqrt(1 - z * z), phi = golden * k;
    const Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    trials.emplace_back(form.value(d), d);
  }
  std::partial_sort(trials.begin(), trials.begin() + kRefined, trials.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  trials.resize(kRefined);
  for (const Vector3d& d : start_directions)
    if (d.norm() > 0) trials.emplace_back(form.value(d.normalized()), d.normalized());

  // Refine each and keep the best.
  double best = -1;
  for (const auto& trial : trials) {
    const Vector3d d = refine_direction(form, trial.second);
    const double v = form.value(d);
    if (v > best) {
      best = v;
      out.director = d;
    }
  }
  out.p4 = p4_from_quartic_sum(best, n);
  return out;
}

std::vector<double> local_cubatic_order(const std::vector<Vector3d>& centres_m,
                                        const std::vector<Quaterniond>& orientations,
                                        double cutoff_m) {
  assert(centres_m.size() == orientations.size());
  const int n = int(centres_m.size());
  std::vector<double> local(n, 0.0);
  if (n == 0) return local;
  std::vector<Matrix3d> r(n), rt(n);
  for (int i = 0; i < n; ++i) {
    r[i] = orientations[i].normalized().toRotationMatrix();
    rt[i] = r[i].transpose();
  }
  const NeighborIndex index(centres_m);
  // Results come in index order: the sum runs in a fixed order, whatever the tree's splits.
  std::vector<int> found;
  for (int i = 0; i < n; ++i) {
    index.within(centres_m[i], cutoff_m, found);
    double sum = 0;
    int neighbours = 0;
    for (const int j : found) {
      if (int(j) == i) continue;
      // c_ab = u_ia . u_jb are the entries of R_i^T R_j; with each row's squares summing
      // to 1, sum_ab (35 c^4 - 30 c^2 + 3) = 35 sum c^4 - 63.
      const Matrix3d c = rt[i] * r[j];
      sum += (35.0 * c.array().square().square().sum() - 63.0) / 42.0;
      ++neighbours;
    }
    local[i] = neighbours > 0 ? sum / neighbours : 0.0;
  }
  return local;
}

CubeAlignment analyze_cube_alignment(const Snapshot& packing, double edge_m,
                                     const std::optional<Quaterniond>& told_frame,
                                     const IdealLattice* lattice) {
  assert(edge_m > 0);
  CubeAlignment out;
  out.frame_was_found = !told_frame.has_value();
  if (told_frame) out.reference_frame = told_frame->normalized();
  const int n = int(packing.particles.size());
  if (n == 0) return out;

  std::vector<Quaterniond> orientations(n);
  std::vector<Vector3d> centres_m(n);
  for (int i = 0; i < n; ++i) {
    orientations[i] = packing.particles[i].orientation.normalized();
    centres_m[i] = packing.particles[i].position_m;
  }

  // Reference frame: told, or the dominant grain; the grain is found either way, so a told
  // frame can be checked against what the cubes did.
  const std::vector<OrientationCluster> grains = cluster_orientations(orientations);
  if (told_frame) {
    out.found_vs_told_deg = cubic_misorientation_rad(grains.front().frame, out.reference_frame) * kDeg;
  } else {
    out.reference_frame = grains.front().frame;
  }

  // Misorientation and alignment.
  out.misorientation_deg.resize(n);
  std::vector<bool> aligned(n);
  int tight = 0, loose = 0;
  for (int i = 0; i < n; ++i) {
    const double deg = cubic_misorientation_rad(out.reference_frame, orientations[i]) * kDeg;
    out.misorientation_deg[i] = deg;
    aligned[i] = deg <= kAlignedLoose_deg;
    tight += deg <= kAlignedTight_deg;
    loose += aligned[i];
  }
  out.aligned_fraction_5deg = double(tight) / n;
  out.aligned_fraction_10deg = double(loose) / n;

  // Positions against the container's lattice, or the grain's own simple-cubic lattice.
  if (lattice) {
    out.lattice_fit = fit_lattice(centres_m, *lattice);
    out.node_distance_edge.resize(n);
    for (int i = 0; i < n; ++i)
      out.node_distance_edge[i] = out.lattice_fit.node_distance_d[i] * lattice->spacing_m / edge_m;
    out.vacancies = out.lattice_fit.vacancies;
  } else {
    out.node_distance_edge = anchored_node_distances_edge(centres_m, aligned, out.reference_frame, edge_m);
  }
  int on_node = 0;
  for (int i = 0; i < n; ++i) on_node += aligned[i] && out.node_distance_edge[i] <= kOnNode_edge;
  out.on_node_fraction = double(on_node) / n;

  // Cubatic order, with the reference frame's axes among the start directions.
  const Matrix3d frame_axes = out.reference_frame.toRotationMatrix();
  const CubaticOrder order =
      cubatic_order(orientations, {frame_axes.col(0), frame_axes.col(1), frame_axes.col(2)});
  out.cubatic_p4 = order.p4;
  out.cubatic_director = order.director;
  out.local_p4 = local_cubatic_order(centres_m, orientations, kLocalCutoff_edge * edge_m);
  return out;
}

Quaterniond corner_lattice_frame(double edge_m) {
  // The unit corner: the edge directions do not depend on the size.
  (void)edge_m;
  const Tetrahedron t = trirectangular_corner(1.0);
  Matrix3d axes;
  axes << t.A.normalized(), t.B.normalized(), t.C.normalized();
  // Edge MA is perpendicular to wall BMC (and so on), so the columns are the inward normals.
  if (axes.determinant() < 0) axes.col(1).swap(axes.col(2));
  return Quaterniond(axes).normalized();
}

}  // namespace packsim
