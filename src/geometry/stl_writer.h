// Writes a triangle mesh as ASCII STL, e.g. to regenerate assets/*.stl (see assets/README.md).
#pragma once

#include <ostream>
#include <string>

#include "geometry/triangle_mesh.h"

namespace packsim {

// "solid <name> / facet normal ... / endsolid <name>"; the facet normal is the unit normal
// of the triangle's winding (zero for a degenerate one). Numbers are written in the shortest
// form that reads back as the same double.
void write_ascii_stl(std::ostream& out, const TriangleMesh& mesh, const std::string& solid_name);

}  // namespace packsim
