#include "scenario/scenario_reader.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "bad_input.h"
#include "support/test_support.h"

namespace packsim {
namespace {

// Every key, each with a value that differs from its default.
const char* kFullScenario = R"(seed = 42
gravity = 3.5

[container]
kind = "cylinder"
edge = 0.2
size = [0.3, 0.4, 0.5]
radius = 0.06
height = 0.12
sides = 48
vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.5]]
file = "meshes/funnel.stl"
scale = 0.001
friction = 0.4
rolling_friction = 0.002
restitution = 0.6

[particles]
shape = "cube"
count = 500
diameter = 0.004
edge = 0.006
rounding = 0.001

[materials.steel]
density = 7800
friction = 0.2
rolling_friction = 0.003
restitution = 0.7
stiffness = 1e6
damping = 50.0
fraction = 3

[materials.glass]
density = 2500.5

[feed]
batch = 7
interval = 0.25
height = 0.3
above_bed = 0.05
clearance = 0.001
speed = 0.2
spin = 1.5

[solver]
timestep = 0.0005
substeps = 4
iterations = 20
precision = "double"
split_impulse = false
sleeping = false
sleep_linear = 0.02
sleep_angular = 2
sleep_time = 0.3
freeze = true
freeze_distance = 0.012
thaw_distance = 0.008
freeze_interval = 0.1
freeze_margin = -1.0
balance_hold = 4.0
balance_kick = 0.03
settle_drift = 0.0002
friction = "anchored"
erp = 0.4
cfm = 0.001
restitution_threshold = 0.03
speculative_contacts = false
ccd = false

[stop]
when = "time"
time = 12.5
rest_speed = 0.004
rest_time = 0.2

[output]
trajectory_interval = 0.1
trajectory_start = 2.5
timeseries_interval = 0.02
checkpoint_every = 7
checkpoint_interval = 30
alignment_every = 2

[render]
interval = 0.5
view = "top"
color_by = "height"
width = 640
height = 480
supersample = 2
movie = false
fps = 12

[vibration]
amplitude = 0.001
frequency = 25
direction = [0, 0, 2]
start = 1.5
stop = 9.0
)";

TEST(ReadScenario, FullScenarioReadsEveryKey) {
  const ScenarioSpec s = read_scenario_text(kFullScenario, "full.toml");
  EXPECT_EQ(s.source_file, "full.toml");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.gravity_m_per_s2, 3.5);

  const ContainerSpec& c = s.container;
  EXPECT_EQ(c.kind, ContainerKind::Cylinder);
  EXPECT_EQ(c.edge_m, 0.2);
  EXPECT_EQ(c.size_m, (std::array<double, 3>{0.3, 0.4, 0.5}));
  EXPECT_EQ(c.radius_m, 0.06);
  EXPECT_EQ(c.height_m, 0.12);
  EXPECT_EQ(c.sides, 48);
  ASSERT_EQ(c.vertices_m.size(), 4u);
  EXPECT_EQ(c.vertices_m[1], (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(c.vertices_m[3], (std::array<double, 3>{0, 0, 1.5}));
  EXPECT_EQ(c.file, "meshes/funnel.stl");
  EXPECT_EQ(c.scale, 0.001);
  EXPECT_EQ(c.wall.friction, 0.4);
  EXPECT_EQ(c.wall.rolling_friction, 0.002);
  EXPECT_EQ(c.wall.restitution, 0.6);

  const ParticlesSpec& p = s.particles;
  EXPECT_EQ(p.shape, ParticleShape::Cube);
  EXPECT_EQ(p.count, 500);
  EXPECT_EQ(p.diameter_m, 0.004);
  EXPECT_EQ(p.edge_m, 0.006);
  EXPECT_EQ(p.rounding_m, 0.001);

  // Name order, not file order: glass is type 1, steel type 2.
  ASSERT_EQ(s.materials.size(), 2u);
  const MaterialSpec& glass = s.materials[0];
  const MaterialSpec& steel = s.materials[1];
  EXPECT_EQ(glass.name, "glass");
  EXPECT_EQ(glass.density_kg_per_m3, 2500.5);
  EXPECT_EQ(glass.friction, MaterialSpec{}.friction);
  EXPECT_FALSE(glass.stiffness_n_per_m);
  EXPECT_EQ(steel.name, "steel");
  EXPECT_EQ(steel.density_kg_per_m3, 7800);
  EXPECT_EQ(steel.friction, 0.2);
  EXPECT_EQ(steel.rolling_friction, 0.003);
  EXPECT_EQ(steel.restitution, 0.7);
  EXPECT_EQ(steel.stiffness_n_per_m, 1e6);
  EXPECT_EQ(steel.damping_n_s_per_m, 50.0);
  EXPECT_EQ(steel.fraction, 3.0);

  const FeedSpec& f = s.feed;
  EXPECT_EQ(f.batch, 7);
  EXPECT_EQ(f.interval_s, 0.25);
  EXPECT_EQ(f.height_m, 0.3);
  EXPECT_EQ(f.above_bed_m, 0.05);
  EXPECT_EQ(f.clearance_m, 0.001);
  EXPECT_EQ(f.speed_m_per_s, 0.2);
  EXPECT_EQ(f.spin_rad_per_s, 1.5);

  const SolverSpec& v = s.solver;
  EXPECT_EQ(v.timestep_s, 0.0005);
  EXPECT_EQ(v.substeps, 4);
  EXPECT_EQ(v.iterations, 20);
  EXPECT_EQ(v.precision, Precision::Double);
  EXPECT_FALSE(v.split_impulse);
  EXPECT_FALSE(v.sleeping);
  EXPECT_EQ(v.sleep_linear_m_per_s, 0.02);
  EXPECT_EQ(v.sleep_angular_rad_per_s, 2.0);
  EXPECT_EQ(v.sleep_time_s, 0.3);
  EXPECT_EQ(v.freeze, std::optional<bool>(true));
  EXPECT_EQ(v.freeze_distance_m, 0.012);
  EXPECT_EQ(v.thaw_distance_m, 0.008);
  EXPECT_EQ(v.freeze_interval_s, 0.1);
  EXPECT_EQ(v.freeze_margin_m, -1.0);
  EXPECT_EQ(v.balance_hold_s, 4.0);
  EXPECT_EQ(v.balance_kick_m_per_s, 0.03);
  EXPECT_EQ(v.settle_drift_m, 0.0002);
  EXPECT_FALSE(v.ccd);
  EXPECT_EQ(v.friction, FrictionModel::Anchored);
  EXPECT_EQ(v.erp, 0.4);
  EXPECT_EQ(v.cfm, 0.001);
  EXPECT_EQ(v.restitution_threshold_m_per_s, 0.03);
  EXPECT_FALSE(v.speculative_contacts);

  EXPECT_EQ(s.stop.when, StopWhen::Time);
  EXPECT_EQ(s.stop.time_s, 12.5);
  EXPECT_EQ(s.stop.rest_speed_m_per_s, 0.004);
  EXPECT_EQ(s.stop.rest_time_s, 0.2);

  EXPECT_EQ(s.output.trajectory_interval_s, 0.1);
  EXPECT_EQ(s.output.trajectory_start_s, 2.5);
  EXPECT_EQ(s.output.timeseries_interval_s, 0.02);
  EXPECT_EQ(s.output.checkpoint_every, 7);
  EXPECT_EQ(s.output.checkpoint_interval_s, 30.0);
  EXPECT_EQ(s.output.alignment_every, 2);
  EXPECT_EQ(s.vibration.amplitude_m, 0.001);
  EXPECT_EQ(s.vibration.frequency_hz, 25.0);
  EXPECT_EQ(s.vibration.direction[2], 2.0);
  EXPECT_EQ(s.vibration.start_s, 1.5);
  EXPECT_EQ(s.vibration.stop_s, 9.0);
  EXPECT_EQ(s.render.interval_s, 0.5);
  EXPECT_EQ(s.render.view, "top");
  EXPECT_EQ(s.render.color_by, "height");
  EXPECT_EQ(s.render.width_px, 640);
  EXPECT_EQ(s.render.height_px, 480);
  EXPECT_EQ(s.render.supersample, 2);
  EXPECT_FALSE(s.render.movie);
  EXPECT_EQ(s.render.fps, 12);

  Diagnostics diag;
  validate(s, diag);
  EXPECT_TRUE(diag.empty()) << diag.render();
}

TEST(ReadScenario, RecordsLocationOfEveryValueRead) {
  const ScenarioSpec s = read_scenario_text(kFullScenario, "full.toml");
  const SourceLoc d = s.locations.at("particles.diameter");
  EXPECT_EQ(d.file, "full.toml");
  EXPECT_EQ(d.line, 21);
  EXPECT_EQ(d.column, 12);
  EXPECT_EQ(d.text, "diameter = 0.004");
  // Arrays are located at the array.
  EXPECT_EQ(s.locations.at("container.vertices").line, 11);
  EXPECT_EQ(s.locations.at("container.vertices").column, 12);
  EXPECT_EQ(s.locations.at("container.size").column, 8);
  EXPECT_EQ(s.locations.at("materials.steel.damping").line, 31);
  EXPECT_EQ(s.locations.at("seed").line, 1);
  // Every key of the file is recorded (the keys list has <name> where the file has names).
  for (std::string key : known_scenario_keys()) {
    const std::string placeholder = "<name>";
    const auto at = key.find(placeholder);
    if (at != std::string::npos) key.replace(at, placeholder.size(), "steel");
    EXPECT_EQ(s.locations.count(key), 1u) << key;
  }
}

TEST(ReadScenario, EmptyFileGivesDefaults) {
  const ScenarioSpec s = read_scenario_text("", "empty.toml");
  const ScenarioSpec d;
  EXPECT_EQ(s.seed, d.seed);
  EXPECT_EQ(s.gravity_m_per_s2, 9.81);
  EXPECT_EQ(s.container.kind, ContainerKind::Tetra1);
  EXPECT_EQ(s.container.edge_m, d.container.edge_m);
  EXPECT_EQ(s.particles.shape, ParticleShape::Sphere);
  EXPECT_EQ(s.particles.count, d.particles.count);
  EXPECT_EQ(s.particles.diameter_m, d.particles.diameter_m);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
  EXPECT_EQ(s.materials[0].density_kg_per_m3, 2500.0);
  EXPECT_EQ(s.feed.batch, d.feed.batch);
  EXPECT_FALSE(s.feed.height_m);
  EXPECT_FALSE(s.feed.above_bed_m);
  EXPECT_EQ(s.solver.timestep_s, d.solver.timestep_s);
  EXPECT_EQ(s.solver.precision, Precision::Float);
  EXPECT_TRUE(s.solver.split_impulse);
  EXPECT_FALSE(s.solver.sleep_linear_m_per_s);
  EXPECT_FALSE(s.solver.settle_drift_m);  // unset: settled by speed
  EXPECT_FALSE(s.solver.balance_kick_m_per_s);
  EXPECT_FALSE(s.solver.freeze);
  EXPECT_EQ(s.stop.when, StopWhen::Settled);
  EXPECT_FALSE(s.stop.time_s);
  EXPECT_EQ(s.output.timeseries_interval_s, d.output.timeseries_interval_s);
  EXPECT_TRUE(s.locations.empty());

  Diagnostics diag;
  validate(s, diag);
  EXPECT_TRUE(diag.empty()) << diag.render();
}

TEST(ReadScenario, PartialTablesKeepOtherDefaults) {
  const ScenarioSpec s = read_scenario_text("[feed]\nbatch = 3\n[materials.a]\nfriction = 0.9\n", "x");
  EXPECT_EQ(s.feed.batch, 3);
  EXPECT_EQ(s.feed.interval_s, FeedSpec{}.interval_s);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "a");
  EXPECT_EQ(s.materials[0].friction, 0.9);
  EXPECT_EQ(s.materials[0].density_kg_per_m3, MaterialSpec{}.density_kg_per_m3);
}

TEST(ReadScenario, IntegersAreAcceptedAsFloats) {
  const ScenarioSpec s = read_scenario_text("gravity = 10\n[particles]\ndiameter = 1\n", "x");
  EXPECT_EQ(s.gravity_m_per_s2, 10.0);
  EXPECT_EQ(s.particles.diameter_m, 1.0);
}

TEST(ReadScenario, MaterialNamesMayBeQuotedKeys) {
  const ScenarioSpec s = read_scenario_text("[materials.\"glass beads\"]\n[materials.B]\n", "x");
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "B");  // byte order: upper case first
  EXPECT_EQ(s.materials[1].name, "glass beads");
}

TEST(ReadScenario, CollectsAllProblemsBeforeThrowing) {
  const char* text = "seed = \"x\"\n[feed]\nbatch = 1.5\nbach = 1\n[particles]\ncount = true\n";
  try {
    read_scenario_text(text, "multi.toml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    // All four, in file order.
    std::vector<std::string> keys;
    for (const Diagnostic& d : e.diagnostics.errors()) keys.push_back(d.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"seed", "feed.batch", "feed.bach", "particles.count"}));
  }
}

TEST(ReadScenario, ReadsFileAndKeepsPathAsGiven) {
  test::TempDir dir;
  const std::string path = dir.file("s.toml");
  test::write_text(path, "[particles]\ncount = 9\n");
  const ScenarioSpec s = read_scenario(path);
  EXPECT_EQ(s.source_file, path);
  EXPECT_EQ(s.particles.count, 9);
  EXPECT_EQ(s.locations.at("particles.count").file, path);
}

TEST(ReadScenario, ErrorsInFileNameTheFile) {
  test::TempDir dir;
  const std::string path = dir.file("bad.toml");
  test::write_text(path, "[particles]\ncount = -\n");
  try {
    read_scenario(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics.render().rfind(path + ":2:", 0), 0u) << e.diagnostics.render();
  }
}

TEST(ReadScenario, MissingOrUnreadableFileIsInputError) {
  test::TempDir dir;
  for (const std::string& path : {dir.file("nope.toml"), dir.path()}) {
    try {
      read_scenario(path);
      FAIL() << "expected InputError for " << path;
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics.errors().size(), 1u);
      const std::string text = e.diagnostics.errors()[0].text();
      EXPECT_EQ(text.rfind("cannot read scenario file '" + path + "': ", 0), 0u) << text;
    }
  }
  try {
    read_scenario(dir.file("nope.toml"));
  } catch (const InputError& e) {
    EXPECT_NE(e.diagnostics.render().find("No such file or directory"), std::string::npos);
  }
}

// Reader errors: syntax, unknown keys, types, enum words, non-finite numbers, tables.
class ReaderBadInput : public testing::TestWithParam<test::BadInput> {};

TEST_P(ReaderBadInput, ReportsOneErrorAtTheRightPlace) { test::expect_single_error(GetParam()); }

const test::BadInput kReaderBadInputs[] = {
    {"SyntaxError", "[feed]\nbatch = \n", 2, 9, "", "TOML syntax error: "},
    {"SyntaxUnclosedHeader", "seed = 1\n[feed\n", 2, 6, "", "TOML syntax error: "},
    {"DuplicateKeyIsSyntax", "seed = 1\nseed = 2\n", 2, 8, "", "TOML syntax error: "},
    {"UnknownKeySuggests", "[feed]\nbach = 2\n", 2, 1, "feed.bach",
     "unknown key 'feed.bach'; did you mean 'feed.batch'?"},
    {"UnknownDottedKeySuggests", "feed.intervl = 2\n", 1, 6, "feed.intervl",
     "unknown key 'feed.intervl'; did you mean 'feed.interval'?"},
    {"UnknownTableSuggests", "[partcles]\ncount = 3\n", 1, 2, "partcles",
     "unknown key 'partcles'; did you mean 'particles'?"},
    {"UnknownTopLevelKeySuggests", "sed = 3\n", 1, 1, "sed", "did you mean 'seed'?"},
    {"UnknownKeyListsValidKeys", "[stop]\nzzzzzzzz = 1\n", 2, 1, "stop.zzzzzzzz",
     "unknown key 'stop.zzzzzzzz'; valid keys in [stop] are when, time, rest_speed, rest_time"},
    {"UnknownMaterialKeySuggests", "[materials.glass]\ndensty = 1\n", 2, 1, "materials.glass.densty",
     "did you mean 'materials.glass.density'?"},
    {"IntegerGotString", "[feed]\nbatch = \"five\"\n", 2, 9, "feed.batch",
     "feed.batch must be an integer (got string \"five\")"},
    {"IntegerGotFloat", "[particles]\ncount = 2.0\n", 2, 9, "particles.count",
     "particles.count must be an integer (got float 2)"},
    {"IntegerOutOfRange", "[particles]\ncount = 3000000000\n", 2, 9, "particles.count",
     "must be an integer between -2147483648 and 2147483647 (got 3000000000)"},
    {"NegativeSeed", "seed = -1\n", 1, 8, "seed", "seed must be an integer >= 0 (got -1)"},
    {"DateForInteger", "seed = 2020-01-02\n", 1, 8, "seed", "must be an integer (got date 2020-01-02)"},
    {"NumberGotString", "[particles]\ndiameter = \"big\"\n", 2, 12, "particles.diameter",
     "particles.diameter must be a number (got string \"big\")"},
    {"NumberGotBoolean", "gravity = true\n", 1, 11, "gravity", "gravity must be a number (got boolean true)"},
    {"BooleanGotInteger", "[solver]\nsleeping = 1\n", 2, 12, "solver.sleeping",
     "solver.sleeping must be true or false (got integer 1)"},
    {"StringGotInteger", "[container]\nfile = 3\n", 2, 8, "container.file",
     "container.file must be a string (got integer 3)"},
    {"BadEnumWord", "[container]\nkind = \"tetra9\"\n", 2, 8, "container.kind",
     "container.kind must be one of tetra1, tetra2, tetra3, tetra4, tetra5, corner, box, cylinder, "
     "hull, mesh (got \"tetra9\"); did you mean 'tetra1'?"},
    {"BadEnumWordCase", "[particles]\nshape = \"Cube\"\n", 2, 9, "particles.shape",
     "must be one of sphere, cube (got \"Cube\"); did you mean 'cube'?"},
    {"BadEnumWordNoSuggestion", "[stop]\nwhen = \"whenever\"\n", 2, 8, "stop.when",
     "stop.when must be one of settled, time (got \"whenever\")"},
    {"EnumGotInteger", "[solver]\nprecision = 64\n", 2, 13, "solver.precision",
     "solver.precision must be one of float, double (got integer 64)"},
    {"NaN", "[particles]\ndiameter = nan\n", 2, 12, "particles.diameter",
     "particles.diameter must be a finite number (got nan)"},
    {"Infinity", "gravity = -inf\n", 1, 11, "gravity", "gravity must be a finite number (got -inf)"},
    {"NaNInOptional", "[feed]\nheight = +nan\n", 2, 10, "feed.height", "must be a finite number (got nan)"},
    {"NaNInArray", "[container]\nsize = [0.1, nan, 0.1]\n", 2, 14, "container.size",
     "container.size must be an array of 3 finite numbers [x, y, z] (element 2 is nan)"},
    {"ArrayWrongLength", "[container]\nsize = [0.1, 0.1]\n", 2, 8, "container.size",
     "must be an array of 3 finite numbers [x, y, z] (got array of 2 elements)"},
    {"ArrayGotNumber", "[container]\nsize = 0.1\n", 2, 8, "container.size", "(got float 0.1)"},
    {"ArrayElementGotString", "[container]\nsize = [1, \"a\", 1]\n", 2, 12, "container.size",
     "(element 2 is string \"a\")"},
    {"PointsBadPoint", "[container]\nvertices = [[0, 0, 0], [1, 0]]\n", 2, 24, "container.vertices",
     "container.vertices must be an array of [x, y, z] points (point 2: got array of 2 elements)"},
    {"PointsInfElement", "[container]\nvertices = [[0, 0, 0], [1, 0, inf]]\n", 2, 31, "container.vertices",
     "(point 2: element 3 is inf)"},
    {"PointsGotTable", "[container.vertices]\n", 1, 1, "container.vertices",
     "must be an array of [x, y, z] points (got table)"},
    {"SectionNotTable", "feed = 3\n", 1, 8, "feed", "feed must be a table (got integer 3)"},
    {"MaterialsNotTable", "materials = [1]\n", 1, 13, "materials",
     "materials must be a table of [materials.NAME] tables (got array of 1 element)"},
    {"MaterialNotTable", "[materials]\nglass = 1\n", 2, 9, "materials.glass",
     "materials.glass must be a table (got integer 1)"},
    {"TableForNumber", "[particles.diameter]\n", 1, 1, "particles.diameter",
     "particles.diameter must be a number (got table)"},
};

INSTANTIATE_TEST_SUITE_P(Table, ReaderBadInput, testing::ValuesIn(kReaderBadInputs), test::bad_input_name);

}  // namespace
}  // namespace packsim
