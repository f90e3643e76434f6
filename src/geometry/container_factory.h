// Builds the Container a ContainerSpec describes (Table 1 tetrahedra, corner, box, cylinder,
// hull, mesh). Mesh paths are relative to the scenario file's folder.
#pragma once

#include <string>

#include "geometry/container.h"
#include "scenario/scenario_spec.h"

namespace packsim {

// Throws GeometryError naming the key at fault ("container.edge", "container.size",
// "container.radius", "container.height", "container.sides", "container.vertices",
// "container.file", "container.scale"). Kinds are named as to_string(ContainerKind).
// box: x in [-sx/2, sx/2], y in [-sy/2, sy/2], z in [0, height]. cylinder: a prism of `sides`
// faces tangent to the circle of radius r (it contains the cylinder), z in [0, height], the
// faces' outward normals at angles 360 k / sides from +x. mesh: `file` relative to
// scenario_dir unless absolute (or scenario_dir is empty).
Container build_container(const ContainerSpec& spec, const std::string& scenario_dir);

}  // namespace packsim
