#include "scenario/scenario_spec.h"

#include <gtest/gtest.h>

namespace packsim {
namespace {

TEST(ParticleSize, IsDiameterOrEdge) {
  ParticlesSpec p;
  p.diameter_m = 0.004;
  p.edge_m = 0.006;
  EXPECT_EQ(particle_size_m(p), 0.004);
  p.shape = ParticleShape::Cube;
  EXPECT_EQ(particle_size_m(p), 0.006);
}

TEST(ResolvedDefaults, ScaleWithParticleSizeUnlessGiven) {
  ScenarioSpec s;
  s.particles.diameter_m = 0.002;
  EXPECT_DOUBLE_EQ(sleep_linear_m_per_s(s), 0.006);  // 3 sizes per second
  EXPECT_EQ(sleep_angular_rad_per_s(s), 6.0);
  EXPECT_DOUBLE_EQ(rest_speed_m_per_s(s), 0.002);  // 1 size per second
  s.particles.shape = ParticleShape::Cube;
  s.particles.edge_m = 0.01;
  EXPECT_DOUBLE_EQ(sleep_linear_m_per_s(s), 0.03);
  EXPECT_DOUBLE_EQ(rest_speed_m_per_s(s), 0.01);
  s.solver.sleep_linear_m_per_s = 0.5;
  s.solver.sleep_angular_rad_per_s = 0.25;
  s.stop.rest_speed_m_per_s = 0.125;
  EXPECT_EQ(sleep_linear_m_per_s(s), 0.5);
  EXPECT_EQ(sleep_angular_rad_per_s(s), 0.25);
  EXPECT_EQ(rest_speed_m_per_s(s), 0.125);
}

TEST(ToString, GivesTheScenarioWords) {
  EXPECT_STREQ(to_string(ContainerKind::Tetra1), "tetra1");
  EXPECT_STREQ(to_string(ContainerKind::Tetra5), "tetra5");
  EXPECT_STREQ(to_string(ContainerKind::Corner), "corner");
  EXPECT_STREQ(to_string(ContainerKind::Cylinder), "cylinder");
  EXPECT_STREQ(to_string(ContainerKind::Mesh), "mesh");
  EXPECT_STREQ(to_string(ParticleShape::Cube), "cube");
  EXPECT_STREQ(to_string(Precision::Double), "double");
  EXPECT_STREQ(to_string(StopWhen::Time), "time");
}

TEST(ScenarioSpec, DefaultHasOneDefaultMaterial) {
  const ScenarioSpec s;
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "default");
}

}  // namespace
}  // namespace packsim
