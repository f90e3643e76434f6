// Scene: what one image shows, as plain data in world metres: sphere and die instances with
// their colours, the container's walls and edges, and the box the camera frames. Built from a
// Snapshot (never the World), so a dump on disk and a frame during a run render alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/container.h"
#include "io/snapshot.h"
#include "run/prepare_run.h"
#include "render/camera.h"
#include "render/container_geometry.h"
#include "render/image.h"

namespace packsim::render {

struct SphereInstance {
  Eigen::Vector3d centre_m;
  double radius_m;
  Rgb color;
};

struct DieInstance {
  Eigen::Vector3d centre_m;
  Eigen::Quaterniond orientation;  // body -> world
  Eigen::Vector3d half_extents_m;
  Rgb color;
};

// A cut: particles whose centre lies on the far side (normal . centre > offset) are left out,
// as OVITO's Slice modifier does; the container is drawn whole.
struct ClipPlane {
  Eigen::Vector3d normal{1, 0, 0};  // unit
  double offset_m = 0;
  bool keeps(const Eigen::Vector3d& centre_m) const { return normal.dot(centre_m) <= offset_m; }
};

// "x<V", "x>V" (also y, z), or "A,B,C<V" / "A,B,C>V" for the plane A x + B y + C z = V,
// V in metres; keeps the particles whose centre satisfies the inequality. Throws
// std::invalid_argument with what was expected and what was found.
ClipPlane parse_clip(const std::string& text);

struct Scene {
  std::vector<SphereInstance> spheres;
  std::vector<DieInstance> dice;
  std::optional<ContainerGeometry> container;
  Aabb bounds_m;        // container and every particle (clipped ones too)
  FrameExtent extent;   // what the camera frames: container corners and particles (clipped ones too)
  double particle_size_m = 0;   // median sphere diameter or die edge; 0 without particles
  double die_rounding = 0.1;    // rounding radius over edge for the die model
};

enum class Fit {
  All,        // container and particles
  Particles,  // the particles only (a close-up of a small bed in a large container)
};

// `colors` has one entry per particle of `snapshot`. Spheres are particles with radius > 0,
// dice those with half extents > 0. With Fit::Particles and no particles, the container is
// framed.
Scene build_scene(const Snapshot& snapshot, const std::vector<Rgb>& colors, const Container* container,
                  const std::optional<ClipPlane>& clip = std::nullopt, Fit fit = Fit::All);

// build_scene with the run's container (when there is a run) and its die rounding.
Scene build_scene_for_run(const Snapshot& snapshot, const std::vector<Rgb>& colors, const PreparedRun* run,
                          const std::optional<ClipPlane>& clip = std::nullopt, Fit fit = Fit::All);

}  // namespace packsim::render
