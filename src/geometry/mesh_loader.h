// Loads a container mesh (STL, OBJ, PLY) with assimp, merging duplicate vertices, and checks
// that it is closed (every edge shared by exactly two triangles).
#pragma once

#include <string>

#include "geometry/triangle_mesh.h"

namespace packsim {

// Throws GeometryError(key "container.file") when the file is missing, unreadable, has no
// triangles, or is not closed; `scale` multiplies every coordinate (file units -> metres).
TriangleMesh load_closed_mesh(const std::string& path, double scale);

}  // namespace packsim
