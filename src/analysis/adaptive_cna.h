// Adaptive common neighbour analysis (a-CNA): Stukowski, Modelling Simul. Mater. Sci. Eng.
// 20, 045021 (2012), as OVITO implements it. Per particle, an adaptive cutoff from its 12
// (FCC/HCP/ICO) or 14 (BCC) nearest neighbours, then the common-neighbour signatures of the
// bonds: 12 x 421 -> FCC, 6 x 421 + 6 x 422 -> HCP, 12 x 555 -> ICO, 6 x 444 + 8 x 666 -> BCC.
// Neighbours come from a cell grid (analysis/neighbor_grid.h; exact, and for this query
// several times faster than the nanoflann k-d tree): one 14-nearest query per particle, O(N).
// Speed, one thread, Release, 10^6-site FCC crystal: ~1e6 particles/s (grid build included).
//
// Rules exactly as OVITO's adaptive mode (CommonNeighborAnalysisModifier::
// determineStructureAdaptive), which is what the paper ran:
// - Only the 12 (or 14) nearest neighbours are examined; nothing checks that they lie within
//   the local cutoff or that the 13th lies beyond it. The centre is bonded to all of them.
// - 12-neighbour test: r_c = (1 + sqrt 2)/2 * mean of the 12 distances; two neighbours are
//   bonded when their distance is <= r_c. For each of the 12 neighbours j: common neighbours
//   = neighbours of j among the 12; the signature is (their count, bonds among them, bonds in
//   the longest connected chain of those bonds).
// - 14-neighbour test, tried only when the first gives Other: the 8 nearest distances scaled
//   by 2/sqrt 3 (first shell -> lattice constant) plus the 6 next, averaged over 14, times
//   OVITO's constant 1.207 (its rounding of (1 + sqrt 2)/2) gives r_c.
// - A particle with fewer than 12 (14) other particles in the set cannot pass that test.
// Ties in distance are broken by particle index (analysis/neighbor_grid.h). In a perfect
// lattice they only occur at the shell gaps of surface particles, which are Other either way.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "analysis/structure_types.h"

namespace packsim {

struct CnaResult {
  std::vector<StructureType> types;  // one per position
  StructureCounts counts{};          // over all particles
};

// Pure function of the positions (no periodic boundaries). `threads`: worker threads, 0 = one
// per hardware thread; each particle's type depends only on the positions, so the result is
// the same for any thread count.
CnaResult adaptive_cna(const std::vector<Eigen::Vector3d>& positions_m, int threads = 0);

// The per-particle kernel: the type of a particle whose `count` nearest neighbours lie at
// `deltas` (neighbour minus centre), sorted by increasing distance. Only the first 14 are
// read; count < 12 gives Other, count < 14 rules out BCC.
StructureType classify_cna_neighbourhood(const Eigen::Vector3d* deltas, int count);

// Particles of each type among those with include[i] (all when `include` is empty).
StructureCounts count_structures(const std::vector<StructureType>& types,
                                 const std::vector<bool>& include = {});

}  // namespace packsim
