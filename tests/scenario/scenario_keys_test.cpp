// known_scenario_keys() and schema::unit_of_key(): the schema as a list of keys.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "scenario/scenario_reader.h"
#include "scenario/scenario_schema.h"
#include "support/test_support.h"

namespace packsim {
namespace {

TEST(KnownScenarioKeys, ListsEveryKeyOnce) {
  const std::vector<std::string> keys = known_scenario_keys();
  for (const char* k : {"seed", "gravity", "container.kind", "container.vertices", "container.restitution",
                        "particles.rounding", "materials.<name>.density", "materials.<name>.fraction",
                        "feed.above_bed", "solver.sleep_time", "stop.rest_time",
                        "output.timeseries_interval"}) {
    EXPECT_EQ(std::count(keys.begin(), keys.end(), k), 1) << k;
  }
  std::vector<std::string> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "duplicate key";
}

// The README documents every key (a row whose first cell is the key), so the docs cannot
// drift from the schema.
TEST(KnownScenarioKeys, EveryKeyIsDocumentedInReadme) {
  const std::string readme = test::read_text(std::string(PACKSIM_SOURCE_DIR) + "/scenarios/README.md");
  for (const std::string& key : known_scenario_keys()) {
    const std::string leaf = key.substr(key.rfind('.') + 1);
    EXPECT_NE(readme.find("| `" + leaf + "` |"), std::string::npos) << key;
    const std::string table = key.find('.') == std::string::npos ? "" : key.substr(0, key.rfind('.'));
    if (!table.empty()) {
      const std::string heading = table == "materials.<name>" ? "## [materials.NAME]" : "## [" + table + "]";
      EXPECT_NE(readme.find(heading), std::string::npos) << key;
    }
  }
}

TEST(UnitOfKey, GivesTheDeclaredUnit) {
  EXPECT_EQ(schema::unit_of_key("particles.diameter"), "m");
  EXPECT_EQ(schema::unit_of_key("gravity"), "m/s^2");
  EXPECT_EQ(schema::unit_of_key("feed.spin"), "rad/s");
  EXPECT_EQ(schema::unit_of_key("particles.count"), "");
  // Any material name, even one with dots (a quoted TOML key).
  EXPECT_EQ(schema::unit_of_key("materials.glass.density"), "kg/m^3");
  EXPECT_EQ(schema::unit_of_key("materials.a.b.damping"), "N s/m");
}

TEST(UnitOfKey, ThrowsForAKeyTheSchemaLacks) {
  EXPECT_THROW(schema::unit_of_key("particles.diametre"), std::logic_error);
  EXPECT_THROW(schema::unit_of_key("materials.glass.colour"), std::logic_error);
}

}  // namespace
}  // namespace packsim
