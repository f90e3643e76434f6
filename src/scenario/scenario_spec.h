// ScenarioSpec: everything a run needs, as plain data in SI units.
// Produced by read_scenario() (scenario_reader.h), checked by validate() (validate.h),
// written back by write_resolved_toml() (scenario_writer.h). No Bullet, no I/O here.
// Every field and its scenario key, unit and default is documented in scenarios/README.md.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/source_loc.h"
#include "sim/friction_model.h"

namespace packsim {

enum class ContainerKind { Tetra1, Tetra2, Tetra3, Tetra4, Tetra5, Corner, Box, Cylinder, Hull, Mesh };
enum class ParticleShape { Sphere, Cube };
enum class Precision { Float, Double };
enum class StopWhen { Settled, Time };

// Coefficient of restitution of particles and walls alike: what a rigid bed needs to be
// disturbed by a landing no more than the paper's soft one (docs/physics.md, "Restitution").
inline constexpr double kDefaultRestitution = 0.1;

// The wall material of the container. Pair values are mixed with the particle's (sim/contact_mixing.h).
struct WallMaterialSpec {
  double friction = 0.3;          // sliding friction coefficient, dimensionless
  double rolling_friction = 0.001;  // rolling friction coefficient, dimensionless (torque arm / radius)
  double restitution = kDefaultRestitution;  // coefficient of restitution, dimensionless
};

struct ContainerSpec {
  ContainerKind kind = ContainerKind::Tetra1;
  double edge_m = 0.15;                        // tetra1..5, corner: the 'a' of Table 1
  std::array<double, 3> size_m{0.1, 0.1, 0.1};  // box: inner x, y extent and height
  double radius_m = 0.05;                      // cylinder: inner radius
  double height_m = 0.1;                       // cylinder: height
  int sides = 64;                              // cylinder: sides of the polygonal prism standing in for it
  std::vector<std::array<double, 3>> vertices_m;  // hull: points whose convex hull is the cavity
  std::string file;                            // mesh: path to STL/OBJ/PLY (relative to the scenario file)
  double scale = 1.0;                          // mesh: factor from file units to metres
  WallMaterialSpec wall;
};

struct ParticlesSpec {
  ParticleShape shape = ParticleShape::Sphere;
  int count = 200;
  double diameter_m = 0.005;  // spheres
  double edge_m = 0.005;      // cubes: outer edge, rounding included
  double rounding_m = 0.0005;  // cubes: edge/corner rounding radius (= Bullet collision margin)
};

// One particle material. Several materials mix in one feed, drawn with probability `fraction`.
// Materials are keyed by name in the file; their type index (dump column `type`) is their
// 1-based position in name order.
struct MaterialSpec {
  std::string name = "default";
  double density_kg_per_m3 = 2500.0;
  double friction = 0.3;
  double rolling_friction = 0.001;
  double restitution = kDefaultRestitution;
  std::optional<double> stiffness_n_per_m;   // soft contact: only when given (with damping)
  std::optional<double> damping_n_s_per_m;
  double fraction = 1.0;  // relative feed probability
};

struct FeedSpec {
  int batch = 1;                      // N_B
  double interval_s = 0.5;            // T_B
  std::optional<double> height_m;     // release height of centres; default: rim height - 1 size
  std::optional<double> above_bed_m;  // if set: release at most this far above the top particle centre
  double clearance_m = 0.0;           // extra gap kept from walls and other particles at release
  double speed_m_per_s = 0.0;         // initial speed of a fed particle (random direction in the lower hemisphere)
  double spin_rad_per_s = 0.0;        // initial angular speed, random axis
};

struct SolverSpec {
  double timestep_s = 1e-3;
  int substeps = 1;
  int iterations = 10;
  Precision precision = Precision::Float;
  bool split_impulse = true;
  bool sleeping = true;
  std::optional<double> sleep_linear_m_per_s;    // default: 3 particle sizes per second
  std::optional<double> sleep_angular_rad_per_s;  // default: 6 rad/s
  double sleep_time_s = 0.1;
  // Freezing judges settling over a window instead (run/freezer.h): a body still within this
  // distance of where it was sleep_time ago has settled. 0: below the sleeping speeds at
  // every step of sleep_time, the default: the window freezes the spheres of batches of 20 and
  // more before they have found their nodes (docs/results.md, Fig. A4b).
  std::optional<double> settle_drift_m;
  // Freezing settled bodies far from any moving one (run/freezer.h). Default: on for spheres,
  // whose crystal it leaves as it is (docs/accuracy.md); off for cubes, where that is not measured.
  std::optional<bool> freeze;
  std::optional<double> freeze_distance_m;  // default: 3 particle sizes
  std::optional<double> thaw_distance_m;    // default: kDefaultThawDistanceSizes particle sizes
  // A settled sphere freezes only if its centre lies at least this far inside the hull of its
  // supports (geometry/support_margin.h); negative: no check. Default kDefaultFreezeMarginSizes.
  std::optional<double> freeze_margin_m;
  double balance_hold_s = 10.0;  // a balanced sphere still this long freezes after all
  // A balanced sphere is kicked this fast to tip it; 0: never. Default: kDefaultBalanceKickSizesPerS.
  std::optional<double> balance_kick_m_per_s;
  double freeze_interval_s = 0.05;
  // Contact solver tuning (docs/accuracy.md): how friction rows are built, the fraction of a
  // penetration corrected per step (Bullet's contact ERP), the constraint force mixing of
  // contacts (Bullet's global CFM, in its internal units: length = particle size, mass = one
  // particle), and the impact speed below which a contact is inelastic.
  FrictionModel friction = FrictionModel::Sliding;
  double erp = 0.2;
  double cfm = 0.0;
  std::optional<double> restitution_threshold_m_per_s;  // default: 0.2 particle sizes per second
  bool speculative_contacts = true;  // solve contact points before they touch (Bullet's default)
  bool ccd = true;  // continuous collision detection for bodies faster than half their size per step
};

struct StopSpec {
  StopWhen when = StopWhen::Settled;
  std::optional<double> time_s;             // Time: run to this time; Settled: give up at it
  std::optional<double> rest_speed_m_per_s;  // Settled: max speed below this...
  double rest_time_s = 0.05;                // ...for this long, after everything is fed
};

struct OutputSpec {
  double trajectory_interval_s = 0.0;  // 0 = no trajectory dump
  double trajectory_start_s = 0.0;     // the first frame; then every trajectory_interval_s
  double timeseries_interval_s = 0.05;
  // Checkpoints (packsim run --resume): every `checkpoint_every` batches the run passes
  // through a checkpoint (0 = never); the file is written when `checkpoint_interval_s` of wall
  // time have passed since the last one.
  int checkpoint_every = 100;
  double checkpoint_interval_s = 600.0;
  // Dice: every this many batches (just before the next is fed) the packing is analysed and
  // a row goes to alignment.csv (run/alignment_tracker.h); 0 = never. Cubes only.
  int alignment_every = 1;
};

// Frames rendered during the run (render/frame_recorder.h). Without `interval_s` nothing is
// rendered and no OpenGL context is created.
struct RenderSpec {
  std::optional<double> interval_s;  // simulated time between frames
  std::string view = "iso";          // as packsim render --view
  std::string color_by = "auto";     // as packsim render --color-by
  int width_px = 1280;
  int height_px = 720;
  int supersample = 1;               // 1: frames are many; 2 for figures
  bool movie = true;                 // movie.mp4 at the end, where ffmpeg is installed
  double fps = 25;                   // frames per second of the movie
};

// The container shaken as a whole: its walls move as offset(t) = A sin(2 pi f (t - start))
// along `direction` for start <= t < stop, a kinematic body whose velocity the contacts
// see. Without `amplitude_m` the walls are static (and cost nothing).
struct VibrationSpec {
  std::optional<double> amplitude_m;  // A
  double frequency_hz = 30;           // f
  std::array<double, 3> direction{0, 0, 1};  // normalised when used; vertical by default
  double start_s = 0;
  std::optional<double> stop_s;       // unset: until the run ends
};

struct ScenarioSpec {
  std::string source_file;  // the scenario file as given (for messages and relative paths)
  std::uint64_t seed = 1;
  double gravity_m_per_s2 = 9.81;  // along -z; 0 switches gravity off
  ContainerSpec container;
  ParticlesSpec particles;
  std::vector<MaterialSpec> materials{MaterialSpec{}};  // never empty after reading
  FeedSpec feed;
  SolverSpec solver;
  StopSpec stop;
  OutputSpec output;
  RenderSpec render;
  VibrationSpec vibration;
  // Where each dotted key came from (file:line:column, or "--set"); used by validate().
  std::map<std::string, SourceLoc> locations;
};

// The particle's characteristic size: sphere diameter or cube edge. Dimensionless outputs
// (E_g = sum z/d, overlaps as fractions of d) and the internal length unit use it.
double particle_size_m(const ParticlesSpec& p);

// Optional values that were not given resolve to defaults that scale with the particle
// size (scenarios/README.md, "Defaults computed from other values"). These return
// the given value, else the default, so every caller resolves them the same way.
double sleep_linear_m_per_s(const ScenarioSpec& s);    // default: 3 particle sizes per second
double sleep_angular_rad_per_s(const ScenarioSpec& s);  // default: kDefaultSleepAngularRadPerS
double rest_speed_m_per_s(const ScenarioSpec& s);      // default: 1 particle size per second
double freeze_distance_m(const ScenarioSpec& s);       // default: 3 particle sizes
double thaw_distance_m(const ScenarioSpec& s);         // default: kDefaultThawDistanceSizes
double freeze_margin_m(const ScenarioSpec& s);         // default: kDefaultFreezeMarginSizes
double restitution_threshold_m_per_s(const ScenarioSpec& s);  // default: kDefaultRestitutionThresholdSizesPerS
// Not size-dependent: stop.time, else 30 s after the last batch is released.
double stop_time_s(const ScenarioSpec& s);  // default: (batches - 1) x feed.interval + kDefaultStopAfterFeedS
bool freeze_on(const ScenarioSpec& s);      // default: spheres freeze, cubes do not
double settle_drift_m(const ScenarioSpec& s);  // default: 0, settled by speed
double balance_kick_m_per_s(const ScenarioSpec& s);  // default: kDefaultBalanceKickSizesPerS

// The defaults themselves, for the writer and the docs.
double default_sleep_linear_m_per_s(const ParticlesSpec& p);
double default_rest_speed_m_per_s(const ParticlesSpec& p);
inline constexpr double kDefaultSleepAngularRadPerS = 6.0;
// Bullet's restitution threshold is 0.2 of its length units per second; packsim's length
// unit is the particle size, so this is the default in particle sizes per second.
inline constexpr double kDefaultRestitutionThresholdSizesPerS = 0.2;
// Freezing distances in particle sizes (docs/performance.md measures the choice).
inline constexpr double kDefaultFreezeDistanceSizes = 3.0;
inline constexpr double kDefaultThawDistanceSizes = 1.2;
inline constexpr double kDefaultFreezeMarginSizes = 0.02;
// Balanced spheres are kicked at 4 d/s, just above the settling speed of 3 d/s (docs/physics.md).
inline constexpr double kDefaultBalanceKickSizesPerS = 4.0;
inline constexpr double kDefaultStopAfterFeedS = 30.0;

const char* to_string(ContainerKind k);
const char* to_string(ParticleShape s);
const char* to_string(Precision p);
const char* to_string(StopWhen w);

}  // namespace packsim
