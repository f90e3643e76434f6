// LAMMPS text dump ("ITEM: ATOMS id type x y z quatw quati quatj quatk radius shapex shapey
// shapez"), the format OVITO and ParaView open with no settings. SI metres; quaternion
// body -> world; radius for spheres; shapex/y/z = half edges for cubes (0 for spheres).
// Extra per-particle columns (analysis labels) can be appended by name.
#pragma once

#include <istream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace packsim {

struct ExtraColumn {
  std::string name;
  std::vector<double> values;  // one per particle, in snapshot order
};

// One frame; doubles are written with 17 significant digits so a dump reads back exactly.
void write_lammps_frame(std::ostream& out, const Snapshot& snapshot,
                        const std::vector<ExtraColumn>& extra = {});

// Reads every frame. Throws std::runtime_error with "file:line: ..." on malformed input
// (missing columns, NaN, bad counts). Columns other than the standard ones go to `extra`.
struct DumpFrame {
  Snapshot snapshot;
  std::map<std::string, std::vector<double>> extra;  // one entry per name in extra_order
  std::vector<std::string> extra_order;  // the extra columns' names in the file's order
};

// A quaternion in a dump (or given to packsim) must be a unit one to this: other programs
// write six digits, float Bullet is unit to about 1e-7. It is kept as written, not normalised.
inline constexpr double kUnitQuaternionTolerance = 1e-3;
std::vector<DumpFrame> read_lammps_dump(std::istream& in, const std::string& name);

}  // namespace packsim
