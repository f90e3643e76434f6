#include "scenario/scenario_writer.h"

#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "scenario/scenario_reader.h"

namespace packsim {
namespace {

// Field-by-field comparison of everything a run uses (not source_file or locations).
void expect_same_spec(const ScenarioSpec& a, const ScenarioSpec& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.gravity_m_per_s2, b.gravity_m_per_s2);
  const ContainerSpec &ca = a.container, &cb = b.container;
  EXPECT_EQ(ca.kind, cb.kind);
  EXPECT_EQ(ca.edge_m, cb.edge_m);
  EXPECT_EQ(ca.size_m, cb.size_m);
  EXPECT_EQ(ca.radius_m, cb.radius_m);
  EXPECT_EQ(ca.height_m, cb.height_m);
  EXPECT_EQ(ca.sides, cb.sides);
  EXPECT_EQ(ca.vertices_m, cb.vertices_m);
  EXPECT_EQ(ca.file, cb.file);
  EXPECT_EQ(ca.scale, cb.scale);
  EXPECT_EQ(ca.wall.friction, cb.wall.friction);
  EXPECT_EQ(ca.wall.rolling_friction, cb.wall.rolling_friction);
  EXPECT_EQ(ca.wall.restitution, cb.wall.restitution);
  EXPECT_EQ(a.particles.shape, b.particles.shape);
  EXPECT_EQ(a.particles.count, b.particles.count);
  EXPECT_EQ(a.particles.diameter_m, b.particles.diameter_m);
  EXPECT_EQ(a.particles.edge_m, b.particles.edge_m);
  EXPECT_EQ(a.particles.rounding_m, b.particles.rounding_m);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    const MaterialSpec &ma = a.materials[i], &mb = b.materials[i];
    EXPECT_EQ(ma.name, mb.name);
    EXPECT_EQ(ma.density_kg_per_m3, mb.density_kg_per_m3);
    EXPECT_EQ(ma.friction, mb.friction);
    EXPECT_EQ(ma.rolling_friction, mb.rolling_friction);
    EXPECT_EQ(ma.restitution, mb.restitution);
    EXPECT_EQ(ma.stiffness_n_per_m, mb.stiffness_n_per_m);
    EXPECT_EQ(ma.damping_n_s_per_m, mb.damping_n_s_per_m);
    EXPECT_EQ(ma.fraction, mb.fraction);
  }
  EXPECT_EQ(a.feed.batch, b.feed.batch);
  EXPECT_EQ(a.feed.interval_s, b.feed.interval_s);
  EXPECT_EQ(a.feed.height_m, b.feed.height_m);
  EXPECT_EQ(a.feed.above_bed_m, b.feed.above_bed_m);
  EXPECT_EQ(a.feed.clearance_m, b.feed.clearance_m);
  EXPECT_EQ(a.feed.speed_m_per_s, b.feed.speed_m_per_s);
  EXPECT_EQ(a.feed.spin_rad_per_s, b.feed.spin_rad_per_s);
  EXPECT_EQ(a.solver.timestep_s, b.solver.timestep_s);
  EXPECT_EQ(a.solver.substeps, b.solver.substeps);
  EXPECT_EQ(a.solver.iterations, b.solver.iterations);
  EXPECT_EQ(a.solver.precision, b.solver.precision);
  EXPECT_EQ(a.solver.split_impulse, b.solver.split_impulse);
  EXPECT_EQ(a.solver.sleeping, b.solver.sleeping);
  EXPECT_EQ(a.solver.sleep_linear_m_per_s, b.solver.sleep_linear_m_per_s);
  EXPECT_EQ(a.solver.sleep_angular_rad_per_s, b.solver.sleep_angular_rad_per_s);
  EXPECT_EQ(a.solver.sleep_time_s, b.solver.sleep_time_s);
  EXPECT_EQ(a.solver.freeze, b.solver.freeze);
  EXPECT_EQ(a.solver.freeze_distance_m, b.solver.freeze_distance_m);
  EXPECT_EQ(a.solver.thaw_distance_m, b.solver.thaw_distance_m);
  EXPECT_EQ(a.solver.freeze_margin_m, b.solver.freeze_margin_m);
  EXPECT_EQ(a.solver.balance_hold_s, b.solver.balance_hold_s);
  EXPECT_EQ(a.solver.balance_kick_m_per_s, b.solver.balance_kick_m_per_s);
  EXPECT_EQ(a.solver.settle_drift_m, b.solver.settle_drift_m);
  EXPECT_EQ(a.solver.freeze_interval_s, b.solver.freeze_interval_s);
  EXPECT_EQ(a.solver.ccd, b.solver.ccd);
  EXPECT_EQ(a.stop.when, b.stop.when);
  EXPECT_EQ(a.stop.time_s, b.stop.time_s);
  EXPECT_EQ(a.stop.rest_speed_m_per_s, b.stop.rest_speed_m_per_s);
  EXPECT_EQ(a.stop.rest_time_s, b.stop.rest_time_s);
  EXPECT_EQ(a.output.trajectory_interval_s, b.output.trajectory_interval_s);
  EXPECT_EQ(a.output.timeseries_interval_s, b.output.timeseries_interval_s);
  EXPECT_EQ(a.output.checkpoint_every, b.output.checkpoint_every);
  EXPECT_EQ(a.output.checkpoint_interval_s, b.output.checkpoint_interval_s);
}

// What the resolved file must read back as: the spec with its size-dependent defaults
// filled in (the writer writes them as values; geometry-dependent ones stay unset).
ScenarioSpec resolved(ScenarioSpec s) {
  s.solver.sleep_linear_m_per_s = sleep_linear_m_per_s(s);
  s.solver.sleep_angular_rad_per_s = sleep_angular_rad_per_s(s);
  s.stop.rest_speed_m_per_s = rest_speed_m_per_s(s);
  s.solver.freeze_distance_m = freeze_distance_m(s);
  s.solver.thaw_distance_m = thaw_distance_m(s);
  s.solver.freeze_margin_m = freeze_margin_m(s);
  s.solver.settle_drift_m = settle_drift_m(s);
  s.solver.balance_kick_m_per_s = balance_kick_m_per_s(s);
  return s;
}

ScenarioSpec round_trip(const ScenarioSpec& s) {
  const std::string text = write_resolved_toml(s);
  try {
    return read_scenario_text(text, "resolved.toml");
  } catch (const InputError& e) {
    ADD_FAILURE() << e.diagnostics.render() << "\n" << text;
    return {};
  }
}

TEST(WriteResolvedToml, DefaultSpecRoundTrips) {
  const ScenarioSpec s;
  expect_same_spec(round_trip(s), resolved(s));
}

TEST(WriteResolvedToml, SphereMixRoundTrips) {
  ScenarioSpec s;
  s.seed = 123456789012345ull;
  s.gravity_m_per_s2 = 9.80665;
  s.container.kind = ContainerKind::Tetra4;
  s.container.edge_m = 0.1 / 3;  // not short in decimal: needs 17 digits
  s.particles.count = 1000;
  s.particles.diameter_m = 0.0049;
  MaterialSpec glass;
  glass.name = "glass";
  glass.density_kg_per_m3 = 2500;
  glass.fraction = 0.7;
  MaterialSpec steel;
  steel.name = "steel";
  steel.density_kg_per_m3 = 7850.25;
  steel.restitution = 0.0;
  steel.stiffness_n_per_m = 2.5e7;
  steel.damping_n_s_per_m = 0.0;
  steel.fraction = 0.3;
  s.materials = {glass, steel};
  s.feed.height_m = 0.12;
  s.feed.above_bed_m = 0.03;
  s.feed.speed_m_per_s = 1e-7;
  s.solver.precision = Precision::Double;
  s.solver.sleep_linear_m_per_s = 0.01;
  s.solver.settle_drift_m = 0.00025;
  s.stop.when = StopWhen::Time;
  s.stop.time_s = 30;
  s.output.trajectory_interval_s = 0.1;
  expect_same_spec(round_trip(s), resolved(s));
  EXPECT_EQ(round_trip(s).solver.sleep_linear_m_per_s, 0.01);  // a given value is kept as given
}

TEST(WriteResolvedToml, CubeScenarioRoundTrips) {
  ScenarioSpec s;
  s.container.kind = ContainerKind::Box;
  s.container.size_m = {0.1, 0.2, 0.30000000000000004};
  s.particles.shape = ParticleShape::Cube;
  s.particles.edge_m = 0.007;
  s.particles.rounding_m = 0.0;
  s.solver.split_impulse = false;
  s.solver.sleeping = false;
  s.stop.rest_time_s = 0;
  expect_same_spec(round_trip(s), resolved(s));
}

TEST(WriteResolvedToml, HullScenarioRoundTrips) {
  ScenarioSpec s;
  s.container.kind = ContainerKind::Hull;
  s.container.vertices_m = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}, {-1e-3, 2.5e-9, 1e300}};
  s.container.wall = WallMaterialSpec{0.25, 0.0, 1.0};
  expect_same_spec(round_trip(s), resolved(s));
}

TEST(WriteResolvedToml, MeshAndCylinderRoundTrip) {
  ScenarioSpec mesh;
  mesh.container.kind = ContainerKind::Mesh;
  mesh.container.file = "meshes/hopper \"v2\".stl";
  mesh.container.scale = 0.001;
  expect_same_spec(round_trip(mesh), resolved(mesh));
  ScenarioSpec cyl;
  cyl.container.kind = ContainerKind::Cylinder;
  cyl.container.radius_m = 0.04;
  cyl.container.height_m = 0.2;
  cyl.container.sides = 96;
  expect_same_spec(round_trip(cyl), resolved(cyl));
}

TEST(WriteResolvedToml, ReadSpecRoundTrips) {
  const ScenarioSpec s = read_scenario_text(
      "seed = 7\n[container]\nkind = \"corner\"\nedge = 0.2\n[particles]\nshape = \"cube\"\nedge = 0.004\n"
      "[materials.\"big glass\"]\ndensity = 2600\n[materials.a]\nfriction = 0.1\n[stop]\nrest_speed = 0.002\n",
      "in.toml");
  expect_same_spec(round_trip(s), resolved(s));
}

TEST(WriteResolvedToml, IsValidTomlWithFloatsAsFloats) {
  ScenarioSpec s;
  s.gravity_m_per_s2 = 10;
  s.materials[0].density_kg_per_m3 = 2500;
  const std::string text = write_resolved_toml(s);
  const toml::table t = toml::parse(text);
  EXPECT_TRUE(t["gravity"].is_floating_point());
  EXPECT_TRUE(t["materials"]["default"]["density"].is_floating_point());
  EXPECT_TRUE(t["seed"].is_integer());
  EXPECT_NE(text.find("gravity = 10.0  # m/s^2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("density = 2500.0  # kg/m^3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("[materials.default]\n"), std::string::npos) << text;
}

TEST(WriteResolvedToml, WritesOnlyKeysTheContainerAndShapeUse) {
  ScenarioSpec s;  // tetra1, spheres
  toml::table t = toml::parse(write_resolved_toml(s));
  EXPECT_TRUE(t["container"]["edge"]);
  for (const char* k : {"size", "radius", "height", "sides", "vertices", "file", "scale"})
    EXPECT_FALSE(t["container"][k]) << k;
  EXPECT_TRUE(t["container"]["friction"]);
  EXPECT_TRUE(t["particles"]["diameter"]);
  EXPECT_FALSE(t["particles"]["edge"]);
  EXPECT_FALSE(t["particles"]["rounding"]);

  s.container.kind = ContainerKind::Box;
  s.particles.shape = ParticleShape::Cube;
  t = toml::parse(write_resolved_toml(s));
  EXPECT_TRUE(t["container"]["size"].is_array());
  EXPECT_FALSE(t["container"]["edge"]);
  EXPECT_FALSE(t["particles"]["diameter"]);
  EXPECT_TRUE(t["particles"]["edge"]);
  EXPECT_TRUE(t["particles"]["rounding"]);
}

TEST(WriteResolvedToml, ResolvesSizeDefaultsAndCommentsGeometryOnes) {
  ScenarioSpec s;
  s.particles.diameter_m = 0.004;
  const std::string text = write_resolved_toml(s);
  const toml::table t = toml::parse(text);
  EXPECT_EQ(t["solver"]["sleep_linear"].value<double>(), 3 * 0.004);
  EXPECT_EQ(t["solver"]["sleep_angular"].value<double>(), 6.0);
  EXPECT_EQ(t["stop"]["rest_speed"].value<double>(), 0.004);
  EXPECT_NE(text.find("# m/s; default: 3 particle sizes per second"), std::string::npos) << text;
  for (const char* k : {"height", "above_bed"}) EXPECT_FALSE(t["feed"][k]) << k;
  EXPECT_FALSE(t["stop"]["time"]);
  EXPECT_FALSE(t["materials"]["default"]["stiffness"]);
  EXPECT_FALSE(t["materials"]["default"]["damping"]);
  EXPECT_NE(text.find("# height not set: the container's rim height - 1 particle size\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("# time not set: 30 s after the last batch is released\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# stiffness not set: rigid contacts"), std::string::npos) << text;
}

TEST(WriteResolvedToml, EmptyMaterialsStayEmpty) {
  ScenarioSpec s;
  s.materials.clear();
  EXPECT_TRUE(round_trip(s).materials.empty());
}

TEST(WriteResolvedToml, NamesTheSourceFile) {
  ScenarioSpec s;
  s.source_file = "scenarios/hsp-spheres.toml";
  EXPECT_EQ(write_resolved_toml(s).rfind("# Resolved packsim scenario from scenarios/hsp-spheres.toml.\n", 0), 0u);
}

}  // namespace
}  // namespace packsim
