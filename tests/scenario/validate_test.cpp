#include "scenario/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bad_input.h"

namespace packsim {
namespace {

TEST(Validate, DefaultSpecIsValid) {
  Diagnostics d;
  validate(ScenarioSpec{}, d);
  EXPECT_TRUE(d.empty()) << d.render();
}

TEST(Validate, MessageNamesKeyBoundUnitAndValue) {
  const ScenarioSpec s = read_scenario_text("[particles]\ndiameter = -0.005\n", "scenarios/hsp-spheres.toml");
  Diagnostics d;
  validate(s, d);
  EXPECT_EQ(d.render(),
            "scenarios/hsp-spheres.toml:2:12: error: particles.diameter must be > 0 m (got -0.005)\n"
            "   diameter = -0.005\n"
            "              ^\n");
}

TEST(Validate, ReportsEveryProblem) {
  const ScenarioSpec s = read_scenario_text(
      "[particles]\ncount = 0\ndiameter = 0\n[feed]\nbatch = 0\n[solver]\ntimestep = -1\n", "x.toml");
  Diagnostics d;
  validate(s, d);
  ASSERT_EQ(d.errors().size(), 4u) << d.render();
  EXPECT_EQ(d.errors()[0].key, "particles.count");
  EXPECT_EQ(d.errors()[1].key, "particles.diameter");
  EXPECT_EQ(d.errors()[2].key, "feed.batch");
  EXPECT_EQ(d.errors()[3].key, "solver.timestep");
}

TEST(Validate, SpecBuiltInCodeIsCheckedToo) {
  ScenarioSpec s;
  s.source_file = "code";
  s.particles.diameter_m = std::nan("");
  s.feed.interval_s = std::numeric_limits<double>::infinity();
  s.materials.clear();
  Diagnostics d;
  validate(s, d);
  ASSERT_EQ(d.errors().size(), 3u) << d.render();
  EXPECT_EQ(d.errors()[0].text(), "particles.diameter must be > 0 m (got nan)");
  EXPECT_EQ(d.errors()[1].key, "materials");
  EXPECT_EQ(d.errors()[2].text(), "feed.interval must be > 0 s (got inf)");
  // Nothing was read, so the location is the file with no line.
  EXPECT_EQ(d.errors()[0].where.file, "code");
  EXPECT_EQ(d.errors()[0].where.line, 0);
}

TEST(Validate, ChecksOnlyTheKeysTheShapeAndKindUse) {
  // A box ignores the tetra edge, a sphere ignores the cube edge.
  const ScenarioSpec s = read_scenario_text(
      "[container]\nkind = \"box\"\nedge = -1\n[particles]\nedge = -1\nrounding = 9\n", "x.toml");
  Diagnostics d;
  validate(s, d);
  EXPECT_TRUE(d.empty()) << d.render();
}

TEST(Validate, DuplicateMaterialNamesInCode) {
  ScenarioSpec s;
  s.materials = {MaterialSpec{}, MaterialSpec{}};
  Diagnostics d;
  validate(s, d);
  ASSERT_EQ(d.errors().size(), 1u);
  EXPECT_EQ(d.errors()[0].text(), "materials.default is defined twice");
}

TEST(Validate, SeedMustFitATomlInteger) {
  ScenarioSpec s;
  s.seed = std::numeric_limits<std::uint64_t>::max();
  Diagnostics d;
  validate(s, d);
  ASSERT_EQ(d.errors().size(), 1u);
  EXPECT_EQ(d.errors()[0].key, "seed");
}

TEST(LocationOf, RecordedOrFileWithoutLine) {
  ScenarioSpec s;
  s.source_file = "a.toml";
  s.locations["feed.batch"] = SourceLoc{"a.toml", 3, 9, "batch = 0"};
  EXPECT_EQ(location_of(s, "feed.batch").line, 3);
  EXPECT_EQ(location_of(s, "feed.batch").text, "batch = 0");
  const SourceLoc none = location_of(s, "feed.interval");
  EXPECT_EQ(none.file, "a.toml");
  EXPECT_EQ(none.line, 0);
  EXPECT_EQ(none.column, 0);
  EXPECT_EQ(none.text, "");
}

// One row per rule (or rule family) of validate(); each snippet breaks exactly one rule.
class ValidateBadInput : public testing::TestWithParam<test::BadInput> {};

TEST_P(ValidateBadInput, ReportsOneErrorAtTheRightPlace) { test::expect_single_error(GetParam()); }

const test::BadInput kValidateBadInputs[] = {
    {"GravityNegative", "gravity = -9.81\n", 1, 11, "gravity", "gravity must be >= 0 m/s^2 (got -9.81)"},
    // [particles]
    {"DiameterNotPositive", "[particles]\ndiameter = -0.005\n", 2, 12, "particles.diameter",
     "particles.diameter must be > 0 m (got -0.005)"},
    {"CountZero", "[particles]\ncount = 0\n", 2, 9, "particles.count", "particles.count must be >= 1 (got 0)"},
    {"CubeEdgeZero", "[particles]\nshape = \"cube\"\nedge = 0\n", 3, 8, "particles.edge",
     "particles.edge must be > 0 m (got 0)"},
    {"CubeRoundingNegative", "[particles]\nshape = \"cube\"\nrounding = -0.001\n", 3, 12, "particles.rounding",
     "particles.rounding must be >= 0 m (got -0.001)"},
    {"CubeRoundingHalfEdge", "[particles]\nshape = \"cube\"\nedge = 0.005\nrounding = 0.0025\n", 4, 12,
     "particles.rounding", "particles.rounding must be < particles.edge / 2 = 0.0025 m (got 0.0025)"},
    // [container]
    {"TetraEdgeZero", "[container]\nkind = \"tetra3\"\nedge = 0\n", 3, 8, "container.edge",
     "container.edge must be > 0 m (got 0)"},
    {"CornerEdgeNegative", "[container]\nkind = \"corner\"\nedge = -1\n", 3, 8, "container.edge",
     "container.edge must be > 0 m (got -1)"},
    {"BoxSizeComponent", "[container]\nkind = \"box\"\nsize = [0.1, 0, 0.1]\n", 3, 8, "container.size",
     "container.size must have all 3 components > 0 m (got [0.1, 0, 0.1])"},
    {"CylinderRadius", "[container]\nkind = \"cylinder\"\nradius = 0\n", 3, 10, "container.radius",
     "container.radius must be > 0 m (got 0)"},
    {"CylinderHeight", "[container]\nkind = \"cylinder\"\nheight = -0.1\n", 3, 10, "container.height",
     "container.height must be > 0 m (got -0.1)"},
    {"CylinderSides", "[container]\nkind = \"cylinder\"\nsides = 7\n", 3, 9, "container.sides",
     "container.sides must be >= 8 (got 7)"},
    // pi sqrt(2 r / (1e-9 max(2 r, h))) = pi sqrt(1e9) = 99 345.9 for r = 0.05 m, h = 0.1 m.
    {"CylinderSidesPastTheHullTolerance", "[container]\nkind = \"cylinder\"\nsides = 99346\n", 3, 9,
     "container.sides", "container.sides must be <= 99345 for radius 0.05 m and height 0.1 m: with more"},
    {"HullTooFewVertices", "[container]\nkind = \"hull\"\nvertices = [[0,0,0],[1,0,0],[0,1,0]]\n", 3, 12,
     "container.vertices", "container.vertices must have at least 4 points to enclose a volume (got 3)"},
    {"HullWithoutVertices", "[container]\nkind = \"hull\"\n", 2, 8, "container.vertices",
     "must have at least 4 points to enclose a volume (got 0)"},
    {"MeshWithoutFile", "[container]\nkind = \"mesh\"\n", 2, 8, "container.file",
     "container.file must name a mesh file when container.kind = \"mesh\" (got nothing)"},
    {"MeshEmptyFile", "[container]\nkind = \"mesh\"\nfile = \"\"\n", 3, 8, "container.file",
     "must name a mesh file"},
    {"MeshScale", "[container]\nkind = \"mesh\"\nfile = \"a.stl\"\nscale = 0\n", 4, 9, "container.scale",
     "container.scale must be > 0 m per file unit (got 0)"},
    {"WallFriction", "[container]\nfriction = -0.1\n", 2, 12, "container.friction",
     "container.friction must be >= 0 (got -0.1)"},
    {"WallRollingFriction", "[container]\nrolling_friction = -1e-3\n", 2, 20, "container.rolling_friction",
     "container.rolling_friction must be >= 0 (got -0.001)"},
    {"WallRestitutionHigh", "[container]\nrestitution = 1.5\n", 2, 15, "container.restitution",
     "container.restitution must be in [0, 1] (got 1.5)"},
    // [materials.NAME]
    {"NoMaterials", "[materials]\n", 1, 1, "materials",
     "materials must define at least one material, e.g. [materials.glass] (got none)"},
    {"MaterialDensity", "[materials.glass]\ndensity = 0\n", 2, 11, "materials.glass.density",
     "materials.glass.density must be > 0 kg/m^3 (got 0)"},
    {"MaterialFriction", "[materials.glass]\nfriction = -1\n", 2, 12, "materials.glass.friction",
     "materials.glass.friction must be >= 0 (got -1)"},
    {"MaterialRollingFriction", "[materials.a]\nrolling_friction = -2\n", 2, 20, "materials.a.rolling_friction",
     "must be >= 0 (got -2)"},
    {"MaterialRestitutionNegative", "[materials.a]\nrestitution = -0.1\n", 2, 15, "materials.a.restitution",
     "materials.a.restitution must be in [0, 1] (got -0.1)"},
    {"MaterialStiffness", "[materials.a]\nstiffness = 0\ndamping = 1\n", 2, 13, "materials.a.stiffness",
     "materials.a.stiffness must be > 0 N/m (got 0)"},
    {"MaterialDamping", "[materials.a]\nstiffness = 1e5\ndamping = -1\n", 3, 11, "materials.a.damping",
     "materials.a.damping must be >= 0 N s/m (got -1)"},
    {"StiffnessWithoutDamping", "[materials.a]\nstiffness = 1e5\n", 2, 13, "materials.a.damping",
     "materials.a.damping must be given in N s/m together with materials.a.stiffness (got nothing)"},
    {"DampingWithoutStiffness", "[materials.a]\ndamping = 3\n", 2, 11, "materials.a.stiffness",
     "materials.a.stiffness must be given in N/m together with materials.a.damping (got nothing)"},
    {"MaterialFraction", "[materials.a]\nfraction = 0\n", 2, 12, "materials.a.fraction",
     "materials.a.fraction must be > 0 (got 0)"},
    // [feed]
    {"FeedBatch", "[feed]\nbatch = 0\n", 2, 9, "feed.batch", "feed.batch must be >= 1 (got 0)"},
    {"FeedInterval", "[feed]\ninterval = 0\n", 2, 12, "feed.interval", "feed.interval must be > 0 s (got 0)"},
    {"FeedHeight", "[feed]\nheight = 0\n", 2, 10, "feed.height", "feed.height must be > 0 m (got 0)"},
    {"FeedAboveBed", "[feed]\nabove_bed = -0.01\n", 2, 13, "feed.above_bed",
     "feed.above_bed must be > 0 m (got -0.01)"},
    {"FeedClearance", "[feed]\nclearance = -1\n", 2, 13, "feed.clearance", "feed.clearance must be >= 0 m (got -1)"},
    {"FeedSpeed", "[feed]\nspeed = -1\n", 2, 9, "feed.speed", "feed.speed must be >= 0 m/s (got -1)"},
    {"FeedSpin", "[feed]\nspin = -1\n", 2, 8, "feed.spin", "feed.spin must be >= 0 rad/s (got -1)"},
    // [solver]
    {"Timestep", "[solver]\ntimestep = 0\n", 2, 12, "solver.timestep", "solver.timestep must be > 0 s (got 0)"},
    {"Substeps", "[solver]\nsubsteps = 0\n", 2, 12, "solver.substeps", "solver.substeps must be >= 1 (got 0)"},
    {"Iterations", "[solver]\niterations = -3\n", 2, 14, "solver.iterations",
     "solver.iterations must be >= 1 (got -3)"},
    {"SleepLinear", "[solver]\nsleep_linear = 0\n", 2, 16, "solver.sleep_linear",
     "solver.sleep_linear must be > 0 m/s (got 0)"},
    {"SleepAngular", "[solver]\nsleep_angular = -1\n", 2, 17, "solver.sleep_angular",
     "solver.sleep_angular must be > 0 rad/s (got -1)"},
    {"SleepTime", "[solver]\nsleep_time = 0\n", 2, 14, "solver.sleep_time", "solver.sleep_time must be > 0 s (got 0)"},
    {"ContactErpAboveOne", "[solver]\nerp = 1.5\n", 2, 7, "solver.erp", "solver.erp must be in (0, 1] (got 1.5)"},
    {"NegativeCfm", "[solver]\ncfm = -0.1\n", 2, 7, "solver.cfm", "solver.cfm must be >= 0 (got -0.1)"},
    {"NegativeRestitutionThreshold", "[solver]\nrestitution_threshold = -1\n", 2, 25, "solver.restitution_threshold", "solver.restitution_threshold must be >= 0 m/s (got -1)"},
    {"NegativeBalanceHold", "[solver]\nbalance_hold = -2\n", 2, 16, "solver.balance_hold", "solver.balance_hold must be >= 0 s (got -2)"},
    {"NegativeBalanceKick", "[solver]\nbalance_kick = -0.1\n", 2, 16, "solver.balance_kick", "solver.balance_kick must be >= 0 m/s (got -0.1)"},
    {"SettleDriftBeyondTheThawMargin", "[solver]\nsettle_drift = 0.002\n", 2, 16, "solver.settle_drift", "solver.settle_drift must be < solver.thaw_distance - 1 particle size = 0.001 m (got 0.002)"},
    {"NegativeSettleDrift", "[solver]\nsettle_drift = -0.001\n", 2, 16, "solver.settle_drift", "solver.settle_drift must be >= 0 m (got -0.001)"},
    {"InfiniteFreezeMargin", "[solver]\nfreeze_margin = inf\n", 2, 17, "solver.freeze_margin", "solver.freeze_margin must be a finite number (got inf)"},
    // [stop]
    {"StopTime", "[stop]\ntime = 0\n", 2, 8, "stop.time", "stop.time must be > 0 s (got 0)"},
    {"StopWhenTimeNeedsTime", "[stop]\nwhen = \"time\"\n", 2, 8, "stop.time",
     "stop.time must be given in s when stop.when = \"time\" (got nothing)"},
    {"RestSpeed", "[stop]\nrest_speed = 0\n", 2, 14, "stop.rest_speed", "stop.rest_speed must be > 0 m/s (got 0)"},
    {"RestTime", "[stop]\nrest_time = -0.5\n", 2, 13, "stop.rest_time", "stop.rest_time must be >= 0 s (got -0.5)"},
    // [output]
    {"TrajectoryInterval", "[output]\ntrajectory_interval = -1\n", 2, 23, "output.trajectory_interval",
     "output.trajectory_interval must be >= 0 s (got -1)"},
    {"TimeseriesInterval", "[output]\ntimeseries_interval = 0\n", 2, 23, "output.timeseries_interval",
     "output.timeseries_interval must be > 0 s (got 0)"},
    {"CheckpointEvery", "[output]\ncheckpoint_every = -1\n", 2, 20, "output.checkpoint_every",
     "output.checkpoint_every must be >= 0 (got -1)"},
    // Well formed but meaningless (scenarios/README.md, "Settings that mean nothing").
    {"TimestepDoesNotResolveTheFall", "[solver]\ntimestep = 0.01\n", 2, 12, "solver.timestep",
     "solver.timestep must be <= 0.00798 s, a quarter of the 0.0319 s a particle takes to fall its own size "
     "(0.005 m at 9.81 m/s^2), or the steps do not resolve the motion (got 0.01)"},
    {"TimestepLongerThanTheFeedInterval", "[solver]\ntimestep = 0.004\n[feed]\ninterval = 0.003\n", 2, 12,
     "solver.timestep", "solver.timestep must be <= feed.interval = 0.003 s, or batches are fed between steps (got 0.004)"},
    {"ShakingPeriodOfTooFewSteps", "[vibration]\namplitude = 0.0005\nfrequency = 200\n", 3, 13, "vibration.frequency",
     "vibration.frequency must be <= 100 Hz: one period must span at least 10 steps of solver.timestep = 0.001 s "
     "(it spans 5) (got 200)"},
    {"TrajectoryBelowTheStep", "[output]\ntrajectory_interval = 1e-300\n", 2, 23, "output.trajectory_interval",
     "output.trajectory_interval must be >= solver.timestep = 0.001 s: the state changes once a step (got 1e-300)"},
    {"TimeseriesBelowTheStep", "[output]\ntimeseries_interval = 0.0001\n", 2, 23, "output.timeseries_interval",
     "output.timeseries_interval must be >= solver.timestep = 0.001 s: the state changes once a step (got 0.0001)"},
    {"RenderIntervalBelowTheStep", "[render]\ninterval = 0.0001\n", 2, 12, "render.interval",
     "render.interval must be >= solver.timestep = 0.001 s: the state changes once a step (got 0.0001)"},
    // Found by fuzz_scenario: unset, stop.time resolved to inf, which the resolved scenario could
    // not hold; set to 1e30 s, the step count overflowed int64 (packsim run's cost estimate).
    {"RunOfTooManySteps", "[stop]\ntime = 1e30\n", 2, 8, "stop.time",
     "stop.time must be <= 1e9 s, 1e12 steps of solver.timestep = 0.001 s (got 1e30)"},
    {"FeedIntervalMakingTheRunEndless", "[particles]\ncount = 3\n[feed]\ninterval = 1e308\n", 4, 12, "stop.time",
     "stop.time must be <= 1e9 s, 1e12 steps of solver.timestep = 0.001 s (got inf s, what it resolves to when "
     "unset: 30 s after the last batch, fed every feed.interval)"},
    {"AbsurdGravity", "gravity = 1e308\n", 1, 11, "gravity", "gravity must be <= 10000 m/s^2 (1000 g) (got 1e308)"},
    {"AbsurdDensity", "[materials.glass]\ndensity = 1e308\n", 2, 11, "materials.glass.density",
     "materials.glass.density must be in [1, 1e5] kg/m^3 (got 1e308)"},
    {"AbsurdDiameter", "[particles]\ndiameter = 100\n", 2, 12, "particles.diameter",
     "particles.diameter must be in [1e-6, 10] m (got 100)"},
    {"CountThatCouldOverflow", "[particles]\ncount = 2147483000\n", 2, 9, "particles.count",
     "particles.count must be in [1, 100000000] (got 2147483000)"},
    {"AbsurdIterations", "[solver]\niterations = 100000\n", 2, 14, "solver.iterations",
     "solver.iterations must be in [1, 10000] (got 100000)"},
    {"AbsurdSubsteps", "[solver]\nsubsteps = 5000\n", 2, 12, "solver.substeps", "solver.substeps must be in [1, 1000] (got 5000)"},
    {"AbsurdFeedSpeed", "[feed]\nspeed = 1000\n", 2, 9, "feed.speed", "feed.speed must be in [0, 100] m/s (got 1000)"},
    {"AbsurdFeedSpin", "[feed]\nspin = 1e6\n", 2, 8, "feed.spin", "feed.spin must be in [0, 10000] rad/s (got 1e6)"},
    {"AbsurdContainerEdge", "[container]\nedge = 1e300\n", 2, 8, "container.edge",
     "container.edge must be in [1e-6, 10000] m (got 1e300)"},
    {"AbsurdCylinderRadius", "[container]\nkind = \"cylinder\"\nradius = 1e5\n", 3, 10, "container.radius",
     "container.radius must be in [1e-6, 10000] m (got 1e5)"},
    {"ThrowFasterThanTheStepsFollow", "[feed]\nspeed = 5\n", 2, 9, "feed.speed",
     "feed.speed must be <= 1.25 m/s (with feed.spin's rim speed): a step of 0.001 s must not move a thrown particle "
     "more than a quarter of its size (got 5)"},
    {"WallsFasterThanTheStepsFollow", "[vibration]\namplitude = 0.01\nfrequency = 30\n", 2, 13, "vibration.amplitude",
     "vibration.amplitude must be <= 0.00663 m: the shaken walls' peak speed 2 pi f A must move them at most a quarter "
     "of a particle size a step (got 0.01)"},
    {"AbsurdStiffness", "[materials.a]\nstiffness = 1e308\ndamping = 0\n", 2, 13, "materials.a.stiffness",
     "materials.a.stiffness must be in [0, 1e10] N/m (got 1e308)"},
    {"StiffnessThatCannotHoldTheWeight", "[materials.a]\nstiffness = 1\ndamping = 0\n", 2, 13, "materials.a.stiffness",
     "materials.a.stiffness must be >= 3.21 N/m: a particle's weight must not sink it into its support by more than a "
     "tenth of its size (got 1)"},
    {"AbsurdFriction", "[materials.a]\nfriction = 1e308\n", 2, 12, "materials.a.friction",
     "materials.a.friction must be in [0, 10] (got 1e308)"},
    {"AbsurdCfm", "[solver]\ncfm = 2\n", 2, 7, "solver.cfm", "solver.cfm must be in [0, 1] (got 2)"},
    {"AbsurdFraction", "[materials.a]\nfraction = 1e308\n", 2, 12, "materials.a.fraction",
     "materials.a.fraction must be in [0, 1e6] (got 1e308)"},
    {"RenderLargerThanTheRendererDraws", "[render]\nwidth = 8192\nsupersample = 3\n", 2, 9, "render.width",
     "render.width times render.supersample (3) must be <= 16384 px, the largest image the renderer can draw (got 8192)"},
};

INSTANTIATE_TEST_SUITE_P(Table, ValidateBadInput, testing::ValuesIn(kValidateBadInputs), test::bad_input_name);

}  // namespace
}  // namespace packsim
