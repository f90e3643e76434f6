// The LAMMPS dump: a frame written and read back is the same (quaternions, shapes, extra
// columns in order), and every malformed dump is refused with its line.
#include "io/lammps_dump.h"

#include <sstream>

#include <gtest/gtest.h>

namespace packsim {
namespace {

Snapshot two_particles() {
  Snapshot s;
  s.step = 123456789012LL;
  s.box_lo_m = {-0.1, -0.2, 0};
  s.box_hi_m = {0.1, 0.2, 0.3};
  ParticleRecord sphere;
  sphere.id = 7;
  sphere.type = 2;
  sphere.position_m = {0.1 / 3, -1e-17, 0.125};
  sphere.radius_m = 0.0025;
  ParticleRecord die;
  die.id = 8;
  die.position_m = {1.0 / 7, 2.0 / 7, 3.0 / 7};
  die.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  die.half_extents_m = {0.004, 0.005, 0.006};
  s.particles = {sphere, die};
  return s;
}

TEST(LammpsDump, AFrameReadsBackExactlyWithItsColumnsInOrder) {
  const Snapshot s = two_particles();
  std::ostringstream out;
  write_lammps_frame(out, s, {{"zeta", {1.5, -2}}, {"alpha", {0.1, 0.2}}});
  std::istringstream in(out.str());
  const std::vector<DumpFrame> frames = read_lammps_dump(in, "t.dump");
  ASSERT_EQ(frames.size(), 1u);
  const DumpFrame& f = frames[0];
  EXPECT_EQ(f.snapshot.step, s.step);
  EXPECT_EQ(f.snapshot.box_lo_m, s.box_lo_m);
  EXPECT_EQ(f.snapshot.box_hi_m, s.box_hi_m);
  ASSERT_EQ(f.snapshot.particles.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const ParticleRecord &a = s.particles[i], &b = f.snapshot.particles[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.position_m, b.position_m);  // 17 digits: bit for bit
    EXPECT_EQ(a.orientation.coeffs(), b.orientation.coeffs());
    EXPECT_EQ(a.radius_m, b.radius_m);
    EXPECT_EQ(a.half_extents_m, b.half_extents_m);
  }
  EXPECT_EQ(f.extra_order, (std::vector<std::string>{"zeta", "alpha"}));
  EXPECT_EQ(f.extra.at("zeta"), (std::vector<double>{1.5, -2}));
}

struct BadDump {
  const char* name;
  const char* atoms;  // the ITEM: ATOMS line and rows, after a sound header
  int line;           // where the reader must point
  const char* says;
};

class BadDumps : public testing::TestWithParam<BadDump> {};

TEST_P(BadDumps, AreRefusedWithTheirLine) {
  const std::string header = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n";
  std::istringstream in(header + GetParam().atoms);
  try {
    read_lammps_dump(in, "bad.dump");
    FAIL() << "read as valid";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.dump:" + std::to_string(GetParam().line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(GetParam().says), std::string::npos) << what;
    EXPECT_EQ(what.find('\x1b'), std::string::npos) << "a terminal escape reached the message";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadDumps,
    testing::Values(
        BadDump{"MoreValuesThanTheHeader", "ITEM: ATOMS id x y z\n1 0 0 0 9\n", 10, "row has 5 values, header has 4"},
        BadDump{"FewerValues", "ITEM: ATOMS id x y z\n1 0 0\n", 10, "row has 3 values, header has 4"},
        BadDump{"ColumnNamedTwice", "ITEM: ATOMS id x y z x\n1 0 0 0 0\n", 9, "column 'x' is named twice"},
        BadDump{"ZeroQuaternion", "ITEM: ATOMS id x y z quatw quati quatj quatk\n1 0 0 0 0 0 0 0\n", 10, "unit one"},
        BadDump{"LongQuaternion", "ITEM: ATOMS id x y z quatw quati quatj quatk\n1 0 0 0 1 1 0 0\n", 10, "unit one"},
        BadDump{"NegativeRadius", "ITEM: ATOMS id x y z radius\n1 0 0 0 -0.001\n", 10, "radius and shapex/y/z must be"},
        BadDump{"AbsurdRadius", "ITEM: ATOMS id x y z radius\n1 0 0 0 1e9\n", 10, "radius and shapex/y/z must be"},
        BadDump{"NegativeType", "ITEM: ATOMS id type x y z\n1 -2 0 0 0\n", 10, "type must be an integer >= 1"},
        BadDump{"FractionalType", "ITEM: ATOMS id type x y z\n1 1.5 0 0 0\n", 10, "type must be an integer >= 1"},
        BadDump{"HugeId", "ITEM: ATOMS id x y z\n1e20 0 0 0\n", 10, "id must be an integer 1 ... 2147483647"},
        BadDump{"ZeroId", "ITEM: ATOMS id x y z\n0 0 0 0\n", 10, "id must be an integer 1 ... 2147483647"},
        BadDump{"NulInANumber", "ITEM: ATOMS id x y z\n1 0.5\x01" "7 0 0\n", 10, "is not a number: '0.5\\x017'"},
        BadDump{"EscapeInAWord", "ITEM: ATOMS id x y z\n1 \x1b[31m 0 0\n", 10, "is not a number: '\\x1B[31m'"},
        BadDump{"NotFinite", "ITEM: ATOMS id x y z\n1 inf 0 0\n", 10, "is not finite"},
        BadDump{"MissingColumn", "ITEM: ATOMS id x y\n1 0 0\n", 9, "missing column 'z'"}),
    [](const testing::TestParamInfo<BadDump>& info) { return std::string(info.param.name); });

TEST(LammpsDump, ATimestepThatIsNoIntegerIsRefused) {
  std::istringstream in("ITEM: TIMESTEP\n12abc\nITEM: NUMBER OF ATOMS\n0\n");
  EXPECT_THROW(read_lammps_dump(in, "t.dump"), std::runtime_error);
  const char text[] = "ITEM: TIMESTEP\n1\0" "2\n";
  std::istringstream nul(std::string(text, sizeof text - 1));
  try {
    read_lammps_dump(nul, "t.dump");
    FAIL() << "read as valid";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("t.dump:2: the timestep must be an integer (got '1\\x002')"), std::string::npos)
        << e.what();
  }
}

TEST(LammpsDump, AFrameOfNoAtomsKeepsItsColumns) {
  // Found by fuzzing: the Python module's read_dump looked the columns up by name and threw.
  std::istringstream in("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                        "ITEM: ATOMS id x y z mark\n");
  const DumpFrame f = read_lammps_dump(in, "t.dump").at(0);
  EXPECT_EQ(f.extra_order, std::vector<std::string>{"mark"});
  ASSERT_EQ(f.extra.count("mark"), 1u);
  EXPECT_TRUE(f.extra.at("mark").empty());
}

TEST(LammpsDump, ADuplicateIdIsRefused) {
  std::istringstream in(
      "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
      "ITEM: ATOMS id x y z\n3 0 0 0\n3 1 1 1\n");
  EXPECT_THROW(read_lammps_dump(in, "t.dump"), std::runtime_error);
}

// Found by fuzz_dump: a frame of 0 atoms listed its extra column in extra_order but had no
// entry for it in extra, so frame.extra.at(name) (the Python module's read_dump) threw.
TEST(LammpsDump, AnEmptyFrameHasEveryExtraColumnItNames) {
  std::istringstream in(
      "ITEM: TIMESTEP\r\n0\r\nITEM: NUMBER OF ATOMS\r\n0\r\nITEM: BOX BOUNDS ff ff ff\r\n0 0\r\n0 0\r\n"
      "0 0\r\nITEM: ATOMS id txpe x y z\r\n");
  const std::vector<DumpFrame> frames = read_lammps_dump(in, "t.dump");
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].extra_order, std::vector<std::string>{"txpe"});
  ASSERT_EQ(frames[0].extra.count("txpe"), 1u);
  EXPECT_TRUE(frames[0].extra.at("txpe").empty());
}

}  // namespace
}  // namespace packsim
