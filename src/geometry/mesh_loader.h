// Loads a container mesh (STL, OBJ, PLY) with assimp, merging duplicate vertices, and checks
// that it is closed (every edge shared by exactly two triangles).
#pragma once

#include <string>

#include "geometry/triangle_mesh.h"

namespace packsim {

// Throws GeometryError(key "container.file") when the file is missing, unreadable, has no
// triangles, or is not closed; `scale` multiplies every coordinate (file units -> metres).
// Closed means every edge is shared by exactly two triangles running along it in opposite
// directions. Vertices within 1e-6 of the mesh size are welded into one (STL repeats every
// corner per triangle), triangles that collapse in welding are dropped, and the result is
// wound outward (reversed if the file winds it inward). assimp reads coordinates as floats,
// so expect ~1e-7 relative round-off. GeometryError("container.scale") for scale <= 0.
TriangleMesh load_closed_mesh(const std::string& path, double scale);

}  // namespace packsim
