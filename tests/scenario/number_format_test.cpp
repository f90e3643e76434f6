#include "scenario/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include <toml++/toml.h>

namespace packsim {
namespace {

TEST(ShortestNumber, PrintsWhatTheUserWrote) {
  EXPECT_EQ(shortest_number(0.005), "0.005");
  EXPECT_EQ(shortest_number(-0.005), "-0.005");
  EXPECT_EQ(shortest_number(2500), "2500");
  EXPECT_EQ(shortest_number(0), "0");
  EXPECT_EQ(shortest_number(1e-7), "1e-7");
  EXPECT_EQ(shortest_number(2.5e-7), "2.5e-7");
  EXPECT_EQ(shortest_number(1e6), "1e6");
  EXPECT_EQ(shortest_number(2.5e7), "2.5e7");
  EXPECT_EQ(shortest_number(1e4), "10000");
  EXPECT_EQ(shortest_number(0.0005), "0.0005");
  EXPECT_EQ(shortest_number(123456789), "123456789");
  EXPECT_EQ(shortest_number(-1.5e-300), "-1.5e-300");
  EXPECT_EQ(shortest_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(shortest_number(std::nan("")), "nan");
  EXPECT_EQ(shortest_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(ShortestNumber, RoundTripsRandomDoubles) {
  std::mt19937_64 rng(1);  // fixed seed: the test is deterministic
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    EXPECT_EQ(std::strtod(shortest_number(x).c_str(), nullptr), x);
  }
  for (double x : {std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min(), -0.0}) {
    EXPECT_EQ(std::strtod(shortest_number(x).c_str(), nullptr), x);
  }
}

TEST(TomlFloat, IsAlwaysATomlFloatThatReadsBackExactly) {
  EXPECT_EQ(toml_float(1), "1.0");
  EXPECT_EQ(toml_float(-0.0), "-0.0");
  EXPECT_EQ(toml_float(2500), "2500.0");
  EXPECT_EQ(toml_float(1e-7), "1e-7");
  EXPECT_EQ(toml_float(1e300), "1e300");
  EXPECT_EQ(toml_float(1e4), "10000.0");
  EXPECT_EQ(toml_float(std::numeric_limits<double>::infinity()), "inf");
  for (double x : {1.0, 0.1, 1e-7, 1e6, 1e21, 123456789.0, 0.1 / 3, -2.5e-300, 5e-324, 1e-5, 2.5e-6}) {
    const toml::table t = toml::parse("v = " + toml_float(x));
    ASSERT_TRUE(t["v"].is_floating_point()) << toml_float(x);
    EXPECT_EQ(*t["v"].value<double>(), x) << toml_float(x);
  }
}

TEST(TomlString, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(toml_string("box"), "\"box\"");
  EXPECT_EQ(toml_string("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  const std::string tricky = "C:\\meshes\\\"x\"\t\xC2\xB5.stl";
  const toml::table t = toml::parse("v = " + toml_string(tricky));
  EXPECT_EQ(*t["v"].value<std::string>(), tricky);
}

TEST(TomlKey, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(toml_key("glass_1-b"), "glass_1-b");
  EXPECT_EQ(toml_key("big glass"), "\"big glass\"");
  EXPECT_EQ(toml_key("a.b"), "\"a.b\"");
  EXPECT_EQ(toml_key(""), "\"\"");
}

}  // namespace
}  // namespace packsim
