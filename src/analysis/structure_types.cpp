#include "analysis/structure_types.h"

namespace packsim {

const char* to_string(StructureType t) {
  switch (t) {
    case StructureType::Other: return "other";
    case StructureType::FCC: return "fcc";
    case StructureType::HCP: return "hcp";
    case StructureType::BCC: return "bcc";
    case StructureType::ICO: return "ico";
  }
  return "?";
}

}  // namespace packsim
