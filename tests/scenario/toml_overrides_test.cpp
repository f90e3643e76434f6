// --set overrides: parse_override() and their effect through read_scenario_text().
#include "scenario/toml_overrides.h"

#include <gtest/gtest.h>

#include "scenario/scenario_reader.h"
#include "scenario/validate.h"

namespace packsim {
namespace {

const char* kBase = R"(seed = 3
[particles]
count = 10
diameter = 0.004
[materials.glass]
density = 2500
[materials.steel]
density = 7800
)";

ScenarioSpec read_with(const std::vector<std::string>& args, const char* text = kBase) {
  std::vector<Override> overrides;
  for (const std::string& a : args) overrides.push_back(parse_override(a));
  return read_scenario_text(text, "base.toml", overrides);
}

Diagnostics errors_with(const std::vector<std::string>& args, const char* text = kBase) {
  try {
    read_with(args, text);
  } catch (const InputError& e) {
    return e.diagnostics;
  }
  return Diagnostics{};
}

TEST(ParseOverride, SplitsAtFirstEquals) {
  const Override o = parse_override("feed.batch=5");
  EXPECT_EQ(o.key, "feed.batch");
  EXPECT_EQ(o.value, "5");
  const Override s = parse_override("container.file=a=b.stl");
  EXPECT_EQ(s.key, "container.file");
  EXPECT_EQ(s.value, "a=b.stl");
  EXPECT_EQ(parse_override(" feed.batch =5").key, "feed.batch");
  EXPECT_EQ(parse_override("feed.height=").value, "");
}

TEST(ParseOverride, RejectsMissingEqualsOrKey) {
  for (const char* bad : {"feed.batch", "=5", " =5", ""}) {
    try {
      parse_override(bad);
      FAIL() << "expected InputError for '" << bad << "'";
    } catch (const InputError& e) {
      ASSERT_EQ(e.diagnostics.errors().size(), 1u);
      EXPECT_EQ(e.diagnostics.errors()[0].where.file, "--set");
      EXPECT_EQ(e.diagnostics.errors()[0].where.text, bad);
      EXPECT_NE(e.diagnostics.errors()[0].text().find("--set expects KEY=VALUE"), std::string::npos);
    }
  }
}

TEST(Overrides, ValuesAreReadAsToml) {
  const ScenarioSpec s = read_with({"seed=9", "gravity=1.5", "solver.sleeping=false",
                                    "container.kind=\"box\"", "container.size=[0.2, 0.3, 4]",
                                    "stop.time=2"});
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.gravity_m_per_s2, 1.5);
  EXPECT_FALSE(s.solver.sleeping);
  EXPECT_EQ(s.container.kind, ContainerKind::Box);
  EXPECT_EQ(s.container.size_m, (std::array<double, 3>{0.2, 0.3, 4.0}));
  EXPECT_EQ(s.stop.time_s, 2.0);  // integer accepted as float, as in the file
}

TEST(Overrides, ReplaceFileValues) {
  const ScenarioSpec s = read_with({"particles.count=77", "particles.diameter=1e-3"});
  EXPECT_EQ(s.particles.count, 77);
  EXPECT_EQ(s.particles.diameter_m, 1e-3);
}

TEST(Overrides, AQuotedKeyPartNamesTheMaterialItQuotes) {
  // Once taken as a new material named "\"glass beads\"", silently making a mixture.
  const char* text = "[particles]\ncount = 10\n[materials.\"glass beads\"]\ndensity = 2500\n";
  const ScenarioSpec s = read_with({"materials.\"glass beads\".density=7800"}, text);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "glass beads");
  EXPECT_EQ(s.materials[0].density_kg_per_m3, 7800);
  const ScenarioSpec dotted = read_with({"materials.'a.b'.density=1000"}, text);
  ASSERT_EQ(dotted.materials.size(), 2u);
  EXPECT_FALSE(errors_with({"materials.\"glass beads.density=1"}, text).empty()) << "an unclosed quote";
}

TEST(Overrides, BareWordIsAString) {
  const ScenarioSpec s = read_with({"container.kind=cylinder", "container.file=meshes/a b.stl",
                                    "particles.shape= cube "});
  EXPECT_EQ(s.container.kind, ContainerKind::Cylinder);
  EXPECT_EQ(s.container.file, "meshes/a b.stl");
  EXPECT_EQ(s.particles.shape, ParticleShape::Cube);
}

TEST(Overrides, CreateMissingKeysAndTables) {
  const ScenarioSpec s = read_with({"feed.batch=4", "feed.height=0.2", "solver.precision=double"});
  EXPECT_EQ(s.feed.batch, 4);
  EXPECT_EQ(s.feed.height_m, 0.2);
  EXPECT_EQ(s.solver.precision, Precision::Double);
}

TEST(Overrides, ReachNestedMaterials) {
  const ScenarioSpec s = read_with({"materials.steel.friction=0.15", "materials.copper.density=8960"});
  ASSERT_EQ(s.materials.size(), 3u);
  EXPECT_EQ(s.materials[0].name, "copper");  // a new material joins in name order
  EXPECT_EQ(s.materials[0].density_kg_per_m3, 8960);
  EXPECT_EQ(s.materials[2].name, "steel");
  EXPECT_EQ(s.materials[2].friction, 0.15);
  EXPECT_EQ(s.materials[2].density_kg_per_m3, 7800);  // the rest of the table is kept
}

TEST(Overrides, CanCreateMaterialsWhenFileHasNone) {
  const ScenarioSpec s = read_with({"materials.sand.density=1600"}, "");
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "sand");
  EXPECT_EQ(s.materials[0].density_kg_per_m3, 1600);
}

TEST(Overrides, InlineTableReplacesTheWholeTable) {
  const ScenarioSpec s = read_with({"materials={a = {density = 1000}}"});
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "a");
  EXPECT_EQ(s.locations.at("materials.a.density").file, "--set");
}

TEST(Overrides, LaterOverrideWins) {
  const ScenarioSpec s = read_with({"feed.batch=2", "feed.batch=6"});
  EXPECT_EQ(s.feed.batch, 6);
  EXPECT_EQ(s.locations.at("feed.batch").text, "feed.batch=6");
}

TEST(Overrides, LocationIsTheOverride) {
  const ScenarioSpec s = read_with({"particles.count=5"});
  const SourceLoc& loc = s.locations.at("particles.count");
  EXPECT_EQ(loc.file, "--set");
  EXPECT_EQ(loc.line, 0);
  EXPECT_EQ(loc.column, 0);
  EXPECT_EQ(loc.text, "particles.count=5");
  EXPECT_EQ(s.locations.at("particles.diameter").file, "base.toml");  // untouched keys keep the file
}

TEST(Overrides, UnknownKeyIsReportedAtTheOverride) {
  const Diagnostics d = errors_with({"feed.bach=5"});
  ASSERT_EQ(d.errors().size(), 1u);
  const Diagnostic& e = d.errors()[0];
  EXPECT_EQ(e.key, "feed.bach");
  EXPECT_EQ(e.text(), "unknown key 'feed.bach'; did you mean 'feed.batch'?");
  EXPECT_EQ(e.where.file, "--set");
  EXPECT_EQ(e.where.line, 0);
  EXPECT_EQ(e.where.text, "feed.bach=5");
  EXPECT_EQ(d.render(), "--set feed.bach=5: error: unknown key 'feed.bach'; did you mean 'feed.batch'?\n");
}

TEST(Overrides, UnknownTableFromOverrideIsReportedAtTheOverride) {
  const Diagnostics d = errors_with({"shaker.frequency=50"});
  ASSERT_EQ(d.errors().size(), 1u);
  EXPECT_EQ(d.errors()[0].key, "shaker");
  EXPECT_EQ(d.errors()[0].where.file, "--set");
  EXPECT_EQ(d.errors()[0].where.text, "shaker.frequency=50");
}

TEST(Overrides, TypeErrorsNameTheOverride) {
  const Diagnostics d = errors_with({"feed.batch=five", "particles.diameter=[1"});
  ASSERT_EQ(d.errors().size(), 2u) << d.render();
  EXPECT_NE(d.render().find("--set feed.batch=five: error: feed.batch must be an integer (got string \"five\")"),
            std::string::npos)
      << d.render();
  EXPECT_NE(d.render().find("--set particles.diameter=[1: error: particles.diameter must be a number "
                            "(got string \"[1\")"),
            std::string::npos)
      << d.render();
}

TEST(Overrides, ValidationNamesTheOverride) {
  const ScenarioSpec s = read_with({"feed.batch=0"});
  Diagnostics d;
  validate(s, d);
  EXPECT_EQ(d.render(), "--set feed.batch=0: error: feed.batch must be >= 1 (got 0)\n");
}

TEST(Overrides, ParentThatIsNotATableIsAnError) {
  const Diagnostics d = errors_with({"particles.count.x=1"});
  ASSERT_EQ(d.errors().size(), 1u) << d.render();
  EXPECT_EQ(d.errors()[0].key, "particles.count.x");
  EXPECT_EQ(d.errors()[0].text(), "cannot set particles.count.x: particles.count is an integer, not a table");
  EXPECT_EQ(d.errors()[0].where.file, "--set");
}

TEST(Overrides, MalformedKeyIsAnError) {
  for (const char* key : {"feed..batch", ".feed", "feed."}) {
    const Diagnostics d = errors_with({std::string(key) + "=1"});
    ASSERT_EQ(d.errors().size(), 1u) << key;
    EXPECT_NE(d.errors()[0].text().find("is not a dotted key"), std::string::npos) << d.render();
  }
}

TEST(Overrides, ReplacingATableWithAValueIsReported) {
  const Diagnostics d = errors_with({"particles=3"});
  ASSERT_EQ(d.errors().size(), 1u) << d.render();
  EXPECT_EQ(d.errors()[0].text(), "particles must be a table (got integer 3)");
  EXPECT_EQ(d.errors()[0].where.file, "--set");
}

}  // namespace
}  // namespace packsim
