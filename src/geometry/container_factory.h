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

// The most sides a cylinder of this radius and height can have (99 345 for 0.05 m by
// 0.1 m): with more, the vertex next to a side face lies within twice the hull's tolerance
// of that face's plane, so neighbouring sides could no longer be told apart, and the prism
// differs from the true cylinder by less than that tolerance (25 pm for 0.05 m by 0.1 m):
// more sides mean nothing physical.
int max_cylinder_sides(double radius_m, double height_m);

}  // namespace packsim
