#include "analysis/adaptive_cna.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <thread>

#include "analysis/neighbor_grid.h"

namespace packsim {

namespace {

using Eigen::Vector3d;

constexpr int kSmallShell = 12;  // FCC, HCP, ICO
constexpr int kLargeShell = 14;  // BCC: 8 first + 6 second shell
// Adaptive cutoff factor, halfway between the first (1) and second (sqrt 2) FCC shells.
const double kCutoffFactor = (1.0 + std::sqrt(2.0)) / 2.0;
// OVITO's BCC factor is written 1.207, its rounding of the value above; kept so a particle on
// the edge of the BCC test is classified as OVITO classifies it.
constexpr double kBccCutoffFactor = 1.207;
// First-shell BCC distance (sqrt 3/2 a) to lattice constant a.
const double kBccFirstShellScale = 2.0 / std::sqrt(3.0);
// Below this many particles per thread, threads cost more than they save.
constexpr int kMinParticlesPerThread = 20000;

using Mask = uint32_t;  // bit j: neighbour j; 14 neighbours fit (popcount below assumes 16)

// SWAR bit count of a 16-bit mask: baseline x86-64 has no popcnt instruction, and
// __builtin_popcount then becomes a library call (measured: a fifth of the kernel's time).
inline int popcount(Mask m) {
  m = m - ((m >> 1) & 0x5555u);
  m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
  m = (m + (m >> 4)) & 0x0F0Fu;
  return static_cast<int>((m + (m >> 8)) & 0x1Fu);
}
inline int lowest_bit(Mask m) { return __builtin_ctz(m); }

// bonds[j]: the neighbours (among the first n) within cutoff of neighbour j; j's own bit clear.
void bond_masks(const Vector3d* deltas, int n, double cutoff2, Mask* bonds) {
  for (int j = 0; j < n; ++j) bonds[j] = 0;
  // Branch-free: whether a pair is bonded is unpredictable, and there are 66 or 91 pairs.
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const Mask bonded = (deltas[a] - deltas[b]).squaredNorm() <= cutoff2;
      bonds[a] |= bonded << b;
      bonds[b] |= bonded << a;
    }
}

// Among the common neighbours `common`: the number of bonds between them, and the number of
// bonds in the largest connected group of those bonds (OVITO's "longest chain": the size, in
// bonds, of a cluster of bonds that share atoms).
void bonds_and_chain(const Mask* bonds, Mask common, int& bond_count, int& longest_chain) {
  int twice_bonds = 0;
  longest_chain = 0;
  Mask unvisited = common;
  while (unvisited) {
    // Flood one connected component from its lowest atom, summing degrees (twice its bonds).
    const Mask seed = Mask{1} << lowest_bit(unvisited);
    Mask component = seed, frontier = seed;
    int twice_component_bonds = 0;
    while (frontier) {
      const int atom = lowest_bit(frontier);
      frontier &= frontier - 1;
      const Mask adjacent = bonds[atom] & common;
      twice_component_bonds += popcount(adjacent);
      const Mask fresh = adjacent & ~component;
      component |= fresh;
      frontier |= fresh;
    }
    unvisited &= ~component;
    twice_bonds += twice_component_bonds;
    longest_chain = std::max(longest_chain, twice_component_bonds / 2);
  }
  bond_count = twice_bonds / 2;
}

// The signature of the bond to neighbour j: (common neighbours, bonds among them, longest
// chain). The common signatures are settled from the bond degrees inside the common set,
// the same answer the general flood fill gives: 2 bonds on 4 atoms form one chain of 2 when
// an atom has both, else two chains of 1; n bonds on n atoms that all have degree 2 form an
// n-cycle when n is 4 or 5 (no smaller cycle leaves the rest with degree 2).
struct Signature {
  int common, bonds, chain;
};

Signature signature(const Mask* bonds, int j) {
  const Mask common = bonds[j];
  Signature sig{popcount(common), 0, 0};
  int twice_bonds = 0, max_degree = 0, min_degree = 32;
  for (Mask rest = common; rest; rest &= rest - 1) {
    const int degree = popcount(bonds[lowest_bit(rest)] & common);
    twice_bonds += degree;
    max_degree = std::max(max_degree, degree);
    min_degree = std::min(min_degree, degree);
  }
  sig.bonds = twice_bonds / 2;
  if (sig.common == 4 && sig.bonds == 2) {
    sig.chain = max_degree == 2 ? 2 : 1;
  } else if ((sig.common == 4 || sig.common == 5) && sig.bonds == sig.common && min_degree == 2 &&
             max_degree == 2) {
    sig.chain = sig.common;
  } else {
    int bond_count = 0;
    bonds_and_chain(bonds, common, bond_count, sig.chain);
  }
  return sig;
}

// FCC / HCP / ICO from the bond masks of the 12 nearest; stops at the first bond whose
// signature is none of 421, 422, 555 (as OVITO's analyzeSmallSignature).
StructureType small_shell_type(const Mask* bonds) {
  int n421 = 0, n422 = 0, n555 = 0;
  for (int j = 0; j < kSmallShell; ++j) {
    const int common_count = popcount(bonds[j]);
    if (common_count != 4 && common_count != 5) return StructureType::Other;
    const Signature sig = signature(bonds, j);
    if (sig.common == 4 && sig.bonds == 2 && sig.chain == 1)
      ++n421;
    else if (sig.common == 4 && sig.bonds == 2 && sig.chain == 2)
      ++n422;
    else if (sig.common == 5 && sig.bonds == 5 && sig.chain == 5)
      ++n555;
    else
      return StructureType::Other;
  }
  if (n421 == 12) return StructureType::FCC;
  if (n421 == 6 && n422 == 6) return StructureType::HCP;
  if (n555 == 12) return StructureType::ICO;
  return StructureType::Other;
}

// BCC from the bond masks of the 14 nearest: 6 x 444 + 8 x 666.
StructureType large_shell_type(const Mask* bonds) {
  int n444 = 0, n666 = 0;
  for (int j = 0; j < kLargeShell; ++j) {
    const int common_count = popcount(bonds[j]);
    if (common_count != 4 && common_count != 6) return StructureType::Other;
    const Signature sig = signature(bonds, j);
    if (sig.common == 4 && sig.bonds == 4 && sig.chain == 4)
      ++n444;
    else if (sig.common == 6 && sig.bonds == 6 && sig.chain == 6)
      ++n666;
    else
      return StructureType::Other;
  }
  return (n444 == 6 && n666 == 8) ? StructureType::BCC : StructureType::Other;
}

int resolve_threads(int requested, int particles) {
  int t = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  t = std::max(1, t);
  return std::max(1, std::min(t, particles / kMinParticlesPerThread));
}

}  // namespace

StructureType classify_cna_neighbourhood(const Vector3d* deltas, int count) {
  if (count < kSmallShell) return StructureType::Other;
  double length[kLargeShell];
  const int n = std::min(count, kLargeShell);
  for (int j = 0; j < n; ++j) length[j] = deltas[j].norm();
  Mask bonds[kLargeShell];

  // 12 neighbours: FCC, HCP, ICO.
  double sum = 0;
  for (int j = 0; j < kSmallShell; ++j) sum += length[j];
  const double cutoff = kCutoffFactor * sum / kSmallShell;
  bond_masks(deltas, kSmallShell, cutoff * cutoff, bonds);
  const StructureType small = small_shell_type(bonds);
  if (small != StructureType::Other || count < kLargeShell) return small;

  // 14 neighbours: BCC.
  sum = 0;
  for (int j = 0; j < 8; ++j) sum += kBccFirstShellScale * length[j];
  for (int j = 8; j < kLargeShell; ++j) sum += length[j];
  const double bcc_cutoff = kBccCutoffFactor * sum / kLargeShell;
  bond_masks(deltas, kLargeShell, bcc_cutoff * bcc_cutoff, bonds);
  return large_shell_type(bonds);
}

CnaResult adaptive_cna(const std::vector<Vector3d>& positions_m, int threads) {
  CnaResult result;
  const int n = static_cast<int>(positions_m.size());
  result.types.assign(n, StructureType::Other);
  if (n == 0) return result;

  // One grid for the frame; one 14-nearest query per particle.
  const NeighborGrid grid(positions_m, kLargeShell);
  const std::vector<int>& order = grid.spatial_order();

  // Each worker takes a contiguous run of the grid's cell order (neighbouring particles, so
  // their cells stay in cache) and writes only its own particles' entries.
  auto classify_range = [&](int begin, int end) {
    int neighbour[kLargeShell];
    double dist2[kLargeShell];
    Vector3d deltas[kLargeShell];
    for (int k = begin; k < end; ++k) {
      const int i = order[k];
      const int found = grid.nearest_of(i, kLargeShell, neighbour, dist2, deltas);
      result.types[i] = classify_cna_neighbourhood(deltas, found);
    }
  };
  const int workers = resolve_threads(threads, n);
  if (workers == 1) {
    classify_range(0, n);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(workers);
    for (int w = 0; w < workers; ++w)
      pool.emplace_back(classify_range, static_cast<int>(int64_t{n} * w / workers),
                        static_cast<int>(int64_t{n} * (w + 1) / workers));
    for (std::thread& t : pool) t.join();
  }

  result.counts = count_structures(result.types);
  return result;
}

StructureCounts count_structures(const std::vector<StructureType>& types,
                                 const std::vector<bool>& include) {
  if (!include.empty() && include.size() != types.size())
    throw std::invalid_argument("count_structures: include has " + std::to_string(include.size()) +
                                " entries for " + std::to_string(types.size()) + " types");
  StructureCounts counts{};
  for (size_t i = 0; i < types.size(); ++i)
    if (include.empty() || include[i]) ++counts[static_cast<int>(types[i])];
  return counts;
}

}  // namespace packsim
