#include "geometry/container_factory.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "geometry/convex_hull.h"
#include "geometry/geometry_error.h"
#include "geometry/mesh_loader.h"
#include "geometry/table1.h"

namespace packsim {

namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// validate() owns the range checks; these only stop a bad value from reaching the hull code,
// which would blame container.vertices for it.
void require_positive(double value, const char* key, const char* unit) {
  if (value > 0 && std::isfinite(value)) return;
  std::ostringstream message;
  message << key << " must be > 0 " << unit << " (got " << value << ")";
  throw GeometryError(key, message.str());
}

Container tetrahedron_container(const char* kind, const Tetrahedron& t) {
  return Container::convex(kind, {t.M, t.A, t.B, t.C});
}

}  // namespace

int max_cylinder_sides(double radius_m, double height_m) {
  // The vertex after a side face's two lies r (1 - cos(3 pi/n) / cos(pi/n)) ~ 4 pi^2 r / n^2
  // inside its plane; the hull's tolerance is kHullRelativeTolerance of the extent,
  // max(2 r, h). Twice the tolerance gives n <= pi sqrt(2 r / (tolerance x extent)).
  const double extent_m = std::max(2 * radius_m, height_m);
  return static_cast<int>(kPi * std::sqrt(2 * radius_m / (kHullRelativeTolerance * extent_m)));
}

Container build_container(const ContainerSpec& spec, const std::string& scenario_dir) {
  const char* kind = to_string(spec.kind);
  switch (spec.kind) {
    case ContainerKind::Tetra1:
    case ContainerKind::Tetra2:
    case ContainerKind::Tetra3:
    case ContainerKind::Tetra4:
    case ContainerKind::Tetra5: {
      require_positive(spec.edge_m, "container.edge", "m");
      const int number = 1 + static_cast<int>(spec.kind) - static_cast<int>(ContainerKind::Tetra1);
      return tetrahedron_container(kind, table1_tetrahedron(number, spec.edge_m));
    }
    case ContainerKind::Corner:
      require_positive(spec.edge_m, "container.edge", "m");
      return tetrahedron_container(kind, trirectangular_corner(spec.edge_m));
    case ContainerKind::Box: {
      for (double s : spec.size_m) require_positive(s, "container.size", "m");
      const double hx = spec.size_m[0] / 2, hy = spec.size_m[1] / 2, h = spec.size_m[2];
      std::vector<Vector3d> v;
      for (double z : {0.0, h})
        for (double y : {-hy, hy})
          for (double x : {-hx, hx}) v.emplace_back(x, y, z);
      return Container::convex(kind, std::move(v));
    }
    case ContainerKind::Cylinder: {
      require_positive(spec.radius_m, "container.radius", "m");
      require_positive(spec.height_m, "container.height", "m");
      if (spec.sides < 3) {
        throw GeometryError("container.sides", "container.sides must be >= 3 (got " +
                                                   std::to_string(spec.sides) + ")");
      }
      const int most_sides = max_cylinder_sides(spec.radius_m, spec.height_m);
      if (spec.sides > most_sides) {
        throw GeometryError("container.sides", "container.sides must be <= " + std::to_string(most_sides) +
                                                   " (got " + std::to_string(spec.sides) + ")");
      }
      // Circumscribed prism: vertices at r / cos(pi/n), so each side face is tangent to the
      // circle of radius r (the prism holds the cylinder). Face k faces angle 2 pi k / n.
      const double rv = spec.radius_m / std::cos(kPi / spec.sides);
      std::vector<Vector3d> v;
      for (double z : {0.0, spec.height_m}) {
        for (int k = 0; k < spec.sides; ++k) {
          const double angle = (2 * k + 1) * kPi / spec.sides;
          v.emplace_back(rv * std::cos(angle), rv * std::sin(angle), z);
        }
      }
      return Container::convex(kind, std::move(v));
    }
    case ContainerKind::Hull: {
      std::vector<Vector3d> v;
      for (const auto& p : spec.vertices_m) v.emplace_back(p[0], p[1], p[2]);
      return Container::convex(kind, std::move(v));
    }
    case ContainerKind::Mesh: {
      namespace fs = std::filesystem;
      if (spec.file.empty()) throw GeometryError("container.file", "container.file is not set");
      const fs::path file(spec.file);
      const fs::path path =
          file.is_absolute() || scenario_dir.empty() ? file : fs::path(scenario_dir) / file;
      return Container::from_mesh(kind, load_closed_mesh(path.string(), spec.scale));
    }
  }
  throw GeometryError("container.kind", "unknown container kind");
}

}  // namespace packsim
