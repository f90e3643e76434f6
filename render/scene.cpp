#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace packsim::render {

namespace {

[[noreturn]] void bad_clip(const std::string& text, const std::string& why) {
  throw std::invalid_argument("--clip: expected x<V, x>V (or y, z) or A,B,C<V in metres (got '" + text + "'" +
                              (why.empty() ? "" : ": " + why) + ")");
}

double number(const std::string& text, const std::string& field) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != field.size() || !std::isfinite(x)) bad_clip(text, "'" + field + "' is not a number");
  return x;
}

}  // namespace

ClipPlane parse_clip(const std::string& text) {
  const std::size_t op = text.find_first_of("<>");
  if (op == std::string::npos || text.find_first_of("<>", op + 1) != std::string::npos) {
    bad_clip(text, "one < or > is needed");
  }
  const std::string lhs = text.substr(0, op), rhs = text.substr(op + 1);
  Eigen::Vector3d n;
  if (lhs == "x") n = Eigen::Vector3d::UnitX();
  else if (lhs == "y") n = Eigen::Vector3d::UnitY();
  else if (lhs == "z") n = Eigen::Vector3d::UnitZ();
  else {
    std::stringstream parts(lhs);
    std::string field;
    int k = 0;
    while (std::getline(parts, field, ',')) {
      if (k == 3) bad_clip(text, "a normal has three components");
      n[k++] = number(text, field);
    }
    if (k != 3) bad_clip(text, "a normal has three components");
  }
  const double length = n.norm();
  if (!(length > 0)) bad_clip(text, "the normal is zero");
  double v = number(text, rhs);
  // Keep n.p < v. "A,B,C>V" is the same plane kept on the other side.
  if (text[op] == '>') {
    n = -n;
    v = -v;
  }
  return ClipPlane{n / length, v / length};
}

Scene build_scene(const Snapshot& snapshot, const std::vector<Rgb>& colors, const Container* container,
                  const std::optional<ClipPlane>& clip, Fit fit) {
  if (colors.size() != snapshot.particles.size()) throw std::logic_error("build_scene: one colour per particle");
  Scene scene;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo(inf, inf, inf), hi = -lo;
  std::vector<double> sizes;
  for (std::size_t i = 0; i < snapshot.particles.size(); ++i) {
    const ParticleRecord& p = snapshot.particles[i];
    const bool sphere = p.radius_m > 0;
    // A die's bounding radius is its half diagonal.
    const double reach = sphere ? p.radius_m : p.half_extents_m.norm();
    lo = lo.cwiseMin(p.position_m - Eigen::Vector3d::Constant(reach));
    hi = hi.cwiseMax(p.position_m + Eigen::Vector3d::Constant(reach));
    sizes.push_back(sphere ? 2 * p.radius_m : 2 * p.half_extents_m.maxCoeff());
    scene.extent.points_m.push_back(p.position_m);
    scene.extent.reach_m.push_back(reach);
    if (clip && !clip->keeps(p.position_m)) continue;
    if (sphere) {
      scene.spheres.push_back({p.position_m, p.radius_m, colors[i]});
    } else if (p.half_extents_m.minCoeff() > 0) {
      scene.dice.push_back({p.position_m, p.orientation.normalized(), p.half_extents_m, colors[i]});
    }
  }
  if (container) {
    scene.container = container_geometry(*container);
    if (fit == Fit::All || snapshot.particles.empty()) {
      for (const Eigen::Vector3d& v : container->vertices_m()) {
        scene.extent.points_m.push_back(v);
        scene.extent.reach_m.push_back(0);
      }
    }
    lo = lo.cwiseMin(container->bounds_m().lo);
    hi = hi.cwiseMax(container->bounds_m().hi);
  }
  if (!(lo.x() <= hi.x())) lo = hi = Eigen::Vector3d::Zero();  // nothing at all: an empty frame at the origin
  scene.bounds_m = Aabb{lo, hi};
  if (!sizes.empty()) {
    std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
    scene.particle_size_m = sizes[sizes.size() / 2];
  }
  return scene;
}

Scene build_scene_for_run(const Snapshot& snapshot, const std::vector<Rgb>& colors, const PreparedRun* run,
                          const std::optional<ClipPlane>& clip, Fit fit) {
  Scene scene = build_scene(snapshot, colors, run ? &run->container : nullptr, clip, fit);
  if (run && run->spec.particles.shape == ParticleShape::Cube && run->spec.particles.edge_m > 0) {
    scene.die_rounding = run->spec.particles.rounding_m / run->spec.particles.edge_m;
  }
  return scene;
}

}  // namespace packsim::render
