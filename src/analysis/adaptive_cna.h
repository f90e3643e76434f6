// Adaptive common neighbour analysis (a-CNA): Stukowski, Modelling Simul. Mater. Sci. Eng.
// 20, 045021 (2012), as OVITO implements it. Per particle, an adaptive cutoff from its 12
// (FCC/HCP/ICO) or 14 (BCC) nearest neighbours, then the common-neighbour signatures of the
// bonds: 12 x 421 -> FCC, 6 x 421 + 6 x 422 -> HCP, 12 x 555 -> ICO, 6 x 444 + 8 x 666 -> BCC.
// Neighbours come from a k-d tree (nanoflann), so the cost is O(N log N).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "analysis/structure_types.h"

namespace packsim {

struct CnaResult {
  std::vector<StructureType> types;  // one per position
  StructureCounts counts{};          // over all particles
};

// Pure function of the positions (no periodic boundaries). Deterministic; threads, if used,
// reduce in a fixed order.
CnaResult adaptive_cna(const std::vector<Eigen::Vector3d>& positions_m);

}  // namespace packsim
