// Local structure classes of the adaptive common neighbour analysis, numbered as OVITO
// numbers them (OTHER 0, FCC 1, HCP 2, BCC 3, ICO 4), so a dump column colours the same there.
#pragma once

#include <array>

namespace packsim {

enum class StructureType : int { Other = 0, FCC = 1, HCP = 2, BCC = 3, ICO = 4 };
inline constexpr int kStructureTypeCount = 5;
const char* to_string(StructureType t);  // "other", "fcc", "hcp", "bcc", "ico"

using StructureCounts = std::array<int, kStructureTypeCount>;

}  // namespace packsim
