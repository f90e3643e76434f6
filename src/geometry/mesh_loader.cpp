#include "geometry/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>
#include <utility>

#include "geometry/geometry_error.h"
#include "geometry/mesh_queries.h"

namespace packsim {

namespace {

using Eigen::Vector3d;

constexpr const char* kKey = "container.file";
// Vertices closer than this fraction of the mesh extent are one vertex. STL stores every
// triangle's corners separately (and assimp keeps them apart because the facet normals
// differ), and exporters may round the copies differently; assimp reads floats (~6e-8
// relative), so 1e-6 merges such copies while keeping features above a millionth of the size.
constexpr double kMergeRelativeTolerance = 1e-6;

void collect(const std::string& path, const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             std::vector<Vector3d>& points, std::vector<std::array<int, 3>>& triangles) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    if (node->mMeshes[m] >= scene->mNumMeshes || !scene->mMeshes[node->mMeshes[m]])
      throw GeometryError(kKey, "mesh '" + path + "': a node names a mesh the file does not have");
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(points.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      points.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: not part of a surface
      triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                           base + static_cast<int>(face.mIndices[1]),
                           base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(path, scene, node->mChildren[c], transform, points, triangles);
}

// Refuses faces that name a vertex past the mesh's list (assimp's PLY reader passes them on,
// and triangulation and collect() would read past the list), and rewrites each mesh's
// primitive types from its faces: assimp's triangulation aborts the program (an ai_assert) when
// they promise polygons that are not there, as its PLY reader writes for a cut face list.
void check_faces(const std::string& path, const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    aiMesh* mesh = scene.mMeshes[m];
    if (!mesh) throw GeometryError(kKey, "mesh '" + path + "': the file's mesh " + std::to_string(m) + " is empty");
    unsigned types = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 0 || !face.mIndices)
        throw GeometryError(kKey, "mesh '" + path + "': face " + std::to_string(f + 1) + " has no vertices");
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) {
          throw GeometryError(kKey, "mesh '" + path + "': face " + std::to_string(f + 1) + " names vertex " +
                                        std::to_string(face.mIndices[k]) + " of a mesh with " +
                                        std::to_string(mesh->mNumVertices) + " (numbered from 0)");
        }
      }
      types |= face.mNumIndices == 1   ? aiPrimitiveType_POINT
               : face.mNumIndices == 2 ? aiPrimitiveType_LINE
               : face.mNumIndices == 3 ? aiPrimitiveType_TRIANGLE
                                       : aiPrimitiveType_POLYGON;
    }
    mesh->mPrimitiveTypes = types;
  }
}

// Welds points within `tol` of each other (grid hashing, cell = tol, 27 neighbour cells);
// returns the new index of every input point.
std::vector<int> weld(const std::vector<Vector3d>& points, double tol,
                      std::vector<Vector3d>& welded) {
  struct KeyHash {
    size_t operator()(const std::array<std::int64_t, 3>& k) const {
      return std::hash<std::int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
    }
  };
  std::unordered_map<std::array<std::int64_t, 3>, std::vector<int>, KeyHash> grid;
  std::vector<int> index(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Vector3d& p = points[i];
    const std::array<std::int64_t, 3> key{static_cast<std::int64_t>(std::floor(p.x() / tol)),
                                          static_cast<std::int64_t>(std::floor(p.y() / tol)),
                                          static_cast<std::int64_t>(std::floor(p.z() / tol))};
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (int w : it->second)
            if ((welded[w] - p).norm() <= tol) {
              found = w;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(welded.size());
      welded.push_back(p);
      grid[key].push_back(found);
    }
    index[i] = found;
  }
  return index;
}

// True unless `path` is a PLY file whose header never ends: assimp 5.2.5's PLY reader loops
// forever on a header without its "end_header" line (found by fuzz_mesh), so such a file is
// refused before. PLY as assimp decides: by the extension .ply, or, for an extension no reader
// claims (.stl and .obj are claimed), by a first line "ply".
bool ply_header_ends(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".stl" || ext == ".obj") return true;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (int n = 0; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (n == 0 && ext != ".ply" && line != "ply") return true;
    if (line == "end_header") return true;
  }
  return false;
}

}  // namespace

TriangleMesh load_closed_mesh(const std::string& path, double scale) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw GeometryError(kKey, "mesh file '" + path + "' does not exist");
  if (fs::is_directory(path, ec))
    throw GeometryError(kKey, "mesh file '" + path + "' is a folder, not a file");
  // A device or a pipe (/dev/zero, /dev/stdin) would be read without end.
  if (!fs::is_regular_file(path, ec))
    throw GeometryError(kKey, "mesh file '" + path + "' is not a regular file");
  if (!(scale > 0) || !std::isfinite(scale))
    throw GeometryError("container.scale", "container.scale must be a finite number > 0 (got " +
                                               std::to_string(scale) + ")");

  if (!ply_header_ends(path))
    throw GeometryError(kKey, "cannot read mesh file '" + path + "': its PLY header has no 'end_header' line");

  // Read. aiProcess_JoinIdenticalVertices only joins vertices whose every attribute matches,
  // which STL's per-facet normals prevent; weld() below merges by position.
  // The faces are checked between reading and post-processing: assimp 5.2.5's readers pass on
  // what its post-processing then trips over (found by fuzz_mesh).
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  auto unreadable = [&] {
    const std::string why = importer.GetErrorString();
    return GeometryError(kKey, "cannot read mesh file '" + path + "': " +
                                   (why.empty() ? std::string("unknown format or no mesh") : why));
  };
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) throw unreadable();
  check_faces(path, *scene);
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode) throw unreadable();
  std::vector<Vector3d> points;
  std::vector<std::array<int, 3>> raw;
  collect(path, scene, scene->mRootNode, aiMatrix4x4(), points, raw);
  if (raw.empty()) throw GeometryError(kKey, "mesh '" + path + "' has no triangles");
  for (Vector3d& p : points) {
    p *= scale;
    if (!p.allFinite())
      throw GeometryError(kKey, "mesh '" + path + "' has a vertex that is not a finite number");
  }

  // Weld coincident vertices; drop triangles that collapse to an edge or point in doing so.
  Vector3d lo = points.front(), hi = points.front();
  for (const Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0)) throw GeometryError(kKey, "mesh '" + path + "' has zero size");
  TriangleMesh mesh;
  const std::vector<int> index = weld(points, kMergeRelativeTolerance * extent, mesh.vertices_m);
  for (const auto& t : raw) {
    const std::array<int, 3> w{index[t[0]], index[t[1]], index[t[2]]};
    if (w[0] != w[1] && w[1] != w[2] && w[2] != w[0]) mesh.triangles.push_back(w);
  }
  if (mesh.triangles.empty())
    throw GeometryError(kKey, "mesh '" + path + "' has no triangles of nonzero size");

  // Closed: every edge belongs to exactly two triangles, which run along it in opposite
  // directions (otherwise inside/outside and the enclosed volume are undefined).
  struct EdgeUse {
    int count = 0;
    int direction = 0;  // +1 per use as (low, high), -1 per use as (high, low)
  };
  std::map<std::pair<int, int>, EdgeUse> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      EdgeUse& e = edges[{std::min(a, b), std::max(a, b)}];
      ++e.count;
      e.direction += a < b ? 1 : -1;
    }
  }
  int open = 0, shared = 0, flipped = 0;
  for (const auto& [edge, use] : edges) {
    if (use.count == 1) ++open;
    if (use.count > 2) ++shared;
    if (use.count == 2 && use.direction != 0) ++flipped;
  }
  auto edges_text = [](int count, const char* what) {
    return std::to_string(count) + (count == 1 ? " edge belongs " : " edges belong ") + what;
  };
  if (open > 0 || shared > 0) {
    std::string what;
    if (open > 0) what += edges_text(open, "to only one triangle");
    if (shared > 0)
      what += (what.empty() ? "" : ", ") + edges_text(shared, "to more than two triangles");
    throw GeometryError(kKey, "mesh '" + path + "' is not closed: " + what);
  }
  if (flipped > 0) {
    throw GeometryError(kKey, "mesh '" + path +
                                  "' is not consistently oriented: " + std::to_string(flipped) +
                                  (flipped == 1 ? " edge is" : " edges are") +
                                  " run in the same direction by both its triangles");
  }
  orient_outward(mesh);
  return mesh;
}

}  // namespace packsim
