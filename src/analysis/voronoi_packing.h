// Local packing fraction of each sphere: its volume over the volume of its Voronoi cell,
// with the container walls as cutting planes (Voro++, Rycroft, Chaos 19, 041111 (2009)).
// The paper reports 0.740 +- 0.005 for the interior particles of its crystal.
#pragma once

#include <vector>

#include "geometry/container.h"
#include "io/snapshot.h"

namespace packsim {

// One value per particle; NaN where Voro++ could not compute a cell (reported, not hidden).
// Convex containers cut cells with their wall planes and the open top is cut at the highest
// particle top; mesh containers are cut by their bounding box only (documented).
std::vector<double> voronoi_local_packing_fraction(const Snapshot& packing, const Container& container);

}  // namespace packsim
