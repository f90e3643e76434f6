// World: the rigid-body simulation, and the only code that talks to Bullet.
// Its API is in SI units; internally lengths are measured in `length_unit_m` (the particle
// size) and masses in `mass_unit_kg`, so Bullet sees bodies of size ~1, which is what its
// tolerances (collision margin 0.04, contact breaking threshold 0.02, split-impulse
// penetration threshold -0.04, all absolute lengths) are tuned for. Time stays in seconds.
// World steps physics; it does not parse, feed, analyse or render.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/plane.h"
#include "geometry/triangle_mesh.h"
#include "sim/friction_model.h"

namespace packsim {

struct WorldSettings {
  double length_unit_m = 1.0;  // Bullet length unit (choose the particle size)
  double mass_unit_kg = 1.0;   // Bullet mass unit (choose one particle's mass)
  double gravity_m_per_s2 = 9.81;  // along -z; 0 = no gravity effect
  double timestep_s = 1e-3;        // one step()
  int substeps = 1;                // Bullet fixed steps per step()
  int iterations = 10;             // sequential-impulse solver iterations
  bool split_impulse = true;
  bool sleeping = true;
  double sleep_linear_m_per_s = 0.015;
  double sleep_angular_rad_per_s = 6.0;
  double sleep_time_s = 0.1;  // below both thresholds this long -> asleep
  bool deterministic_pairs = true;  // sort the overlapping-pair cache (btDispatcherInfo)
  // Continuous collision detection: a body that moves more than half its size in one step is
  // swept, so a fast particle cannot pass through a wall or a particle between two steps.
  bool ccd = true;
  // Contact solver tuning (docs/accuracy.md). Friction rows per contact (friction_model.h);
  // the fraction of a penetration corrected per step (Bullet's contact ERP, m_erp2); the
  // constraint force mixing of every contact (Bullet's m_globalCfm, in internal units:
  // length = length_unit_m, mass = mass_unit_kg, so 1 / cfm = dt k + c of a contact spring);
  // and the impact speed below which a contact is inelastic (unset: Bullet's 0.2 length units
  // per second).
  FrictionModel friction = FrictionModel::Sliding;
  double contact_erp = 0.2;
  double contact_cfm = 0.0;
  std::optional<double> restitution_threshold_m_per_s;
  // Solve contact points before they touch (Bullet's default). Off: only touching points are
  // solved, so an impact keeps its whole approach speed to restitute, at the price of the
  // penetration one step of approach makes (docs/accuracy.md, the bounce problem).
  bool speculative_contacts = true;
  // The walls can be moved (vibration): they are kinematic bodies, whose velocity Bullet
  // derives from each step's displacement and the contacts see. Off: static walls.
  bool moving_walls = false;
};

// Contact properties of one body; pair values are mixed (contact_mixing.h).
struct ContactMaterial {
  double friction = 0.3;
  double rolling_friction = 0.001;  // dimensionless: rolling torque / (normal force x radius)
  double restitution = 0.5;
  std::optional<double> stiffness_n_per_m;  // soft contact, with damping
  std::optional<double> damping_n_s_per_m;
};

enum class BodyShape { Sphere, Box };

struct BodySpec {
  BodyShape shape = BodyShape::Sphere;
  double radius_m = 0.0025;            // sphere
  Eigen::Vector3d half_extents_m{0, 0, 0};  // box, outer (rounding included)
  double rounding_m = 0.0;             // box: edge rounding radius = Bullet margin
  double mass_kg = 1.0;
  Eigen::Vector3d position_m{0, 0, 0};
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d velocity_m_per_s{0, 0, 0};
  Eigen::Vector3d angular_velocity_rad_per_s{0, 0, 0};
  ContactMaterial material;
  int type = 1;  // material index from 1, carried to the dump
};

struct BodyState {
  Eigen::Vector3d position_m;
  Eigen::Quaterniond orientation;
  Eigen::Vector3d velocity_m_per_s;
  Eigen::Vector3d angular_velocity_rad_per_s;
  bool awake;
};

// Work the solver did, summed over all step() calls (used to show effect selection).
struct SolverCounters {
  std::uint64_t contact_rows = 0;
  std::uint64_t friction_rows = 0;
  std::uint64_t rolling_friction_rows = 0;
  std::uint64_t solver_calls = 0;
  // Bodies not frozen, summed over Bullet steps: the work Bullet integrates and solves
  // (docs/performance.md divides Bullet's time by it).
  std::uint64_t dynamic_body_steps = 0;
};

using BodyId = int;  // dense, in order of creation

class World {
 public:
  explicit World(const WorldSettings& settings);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Static walls: inward half-spaces (exact for convex containers) or a triangle mesh.
  void add_wall_planes(const std::vector<Plane>& walls, const ContactMaterial& material);
  void add_wall_mesh(const TriangleMesh& mesh, const ContactMaterial& material);
  BodyId add_body(const BodySpec& spec);

  // One time step of settings.timestep_s (settings.substeps Bullet steps).
  void step();
  // moving_walls only. move_walls_to: the walls reach `offset_m` (from their rest position)
  // at the end of the next step(), moving at constant velocity through its substeps.
  // place_walls_at: put them there now, at rest (a restored run).
  void move_walls_to(const Eigen::Vector3d& offset_m);
  void place_walls_at(const Eigen::Vector3d& offset_m);
  Eigen::Vector3d wall_offset_m() const;
  // The walls stop for good: static again (an active kinematic wall keeps every body it
  // touches awake). They stay where they are; move_walls_to is no longer allowed.
  void make_walls_static();
  // Built with sleeping off (WorldSettings::sleeping), a world may turn it on: allow_sleeping
  // lets bodies added from now on sleep; start_sleeping also lets every body not frozen
  // sleep, counting its time at rest from now.
  void allow_sleeping();
  void start_sleeping();

  int body_count() const;
  BodyState state(BodyId id) const;
  Eigen::Vector3d position_m(BodyId id) const;  // cheaper than state() in hot loops
  bool is_awake(BodyId id) const;
  double speed2_m2_per_s2(BodyId id) const;  // squared linear speed
  double angular_speed2_rad2_per_s2(BodyId id) const;
  // The bodies that are not frozen, in a deterministic order: every per-step scan of the
  // driver walks this list, so a step costs what moves, not the whole pile.
  const std::vector<BodyId>& dynamic_bodies() const;
  const BodySpec& spec(BodyId id) const;
  int awake_count() const;
  bool all_asleep() const { return awake_count() == 0; }
  double kinetic_energy_j() const;
  double max_speed_m_per_s() const;
  // Bring every body out of sleep (e.g. before a time-dependent effect starts).
  void wake_all();
  // Add `dv_m_per_s` to a dynamic body's linear velocity and wake it (run/freezer.h tips a
  // sphere off a saddle this way). A frozen body cannot move: it is an error to kick one.
  void kick(BodyId id, const Eigen::Vector3d& dv_m_per_s);

  // Freezing takes a settled body out of the dynamics: it becomes a static collider, so it
  // still supports its neighbours but joins no simulation island, and a new contact on the
  // pile no longer wakes the whole pile. Thawing restores its mass and inertia, at rest.
  void freeze(BodyId id);
  void thaw(BodyId id);
  bool is_frozen(BodyId id) const;
  int frozen_count() const;

  // Retiring takes a frozen body out of Bullet's world altogether. Bullet's per-step loops
  // (bounding boxes, island tags, broadphase upkeep) walk every object in its world, frozen
  // or not, so a pile of frozen colliders would still cost per step in proportion to the
  // pile. A retired body collides with nothing: the caller must recall it (back as a frozen
  // collider) before any body can reach it (run/freezer.h does).
  void retire(BodyId id);  // frozen -> retired
  void recall(BodyId id);  // retired -> frozen
  bool is_retired(BodyId id) const;
  int retired_count() const;

  // Checkpoints. save_state() writes every body (its spec, exact pose, velocities, sleep
  // state, frozen or not) and the solver counters as text. restore_state() puts that state
  // back and rebuilds Bullet's engine from it, which drops the caches no body state shows
  // (contact manifolds and their warm-start impulses, the pair cache, broadphase trees).
  // A run that goes on past a checkpoint and a run resumed from its file both pass through
  // restore_state(), so they continue identically. On a world with walls but no bodies it
  // adds the saved bodies; otherwise the bodies must be the saved ones, in the same order.
  std::string save_state() const;
  void restore_state(const std::string& state);

  const WorldSettings& settings() const;
  const SolverCounters& solver_counters() const;
  // Names of the physical effects this world creates work for: gravity, friction,
  // rolling_friction, restitution, soft_contact. An effect not listed costs nothing.
  std::vector<std::string> active_effects() const;

  // "float" or "double": the Bullet build this binary is linked with.
  static const char* bullet_precision();
  static int bullet_version();  // e.g. 324

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace packsim
