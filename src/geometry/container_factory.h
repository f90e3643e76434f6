// Builds the Container a ContainerSpec describes (Table 1 tetrahedra, corner, box, cylinder,
// hull, mesh). Mesh paths are relative to the scenario file's folder.
#pragma once

#include <string>

#include "geometry/container.h"
#include "scenario/scenario_spec.h"

namespace packsim {

// Throws GeometryError naming the key at fault.
Container build_container(const ContainerSpec& spec, const std::string& scenario_dir);

}  // namespace packsim
