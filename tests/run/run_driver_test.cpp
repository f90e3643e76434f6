// Whole runs through the library: the paper's headline result, determinism, idle skipping
// and effect selection.
#include "run/run_driver.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "geometry/hsp_lattice.h"
#include "io/lammps_dump.h"
#include "run/prepare_run.h"
#include "scenario/scenario_reader.h"

namespace packsim {
namespace {

constexpr double kD = 0.005;
constexpr double kPi = 3.14159265358979323846;

// The HSP drop protocol of the paper (Table A1 material, N_B = 1, T_B = 0.5 s) at `count`.
std::string hsp_scenario(int count) {
  return "seed = 1\n"
         "[container]\nkind = \"tetra1\"\nedge = 0.06\n"
         "[particles]\nshape = \"sphere\"\ncount = " + std::to_string(count) + "\ndiameter = 0.005\n"
         "[feed]\nbatch = 1\ninterval = 0.5\n";
}

PreparedRun prepared(const std::string& toml, const std::vector<Override>& overrides = {}) {
  return prepare_run(read_scenario_text(toml, "test.toml", overrides));
}

class NullObserver : public RunObserver {};

struct Collected : RunObserver {
  std::vector<TimeseriesRow> rows;
  void on_sample(const TimeseriesRow& r) override { rows.push_back(r); }
};

std::string dump_text(const Snapshot& s) {
  std::ostringstream out;
  write_lammps_frame(out, s);
  return out.str();
}

// Paper Appendix 3: spheres dropped one by one into the HSP sit on the ideal FCC nodes,
// the first in the apex touching all three walls, {100} square layers d/sqrt(2) apart.
// Fed from near the rim of a 30 d container, as the LIGGGHTS reference harness does.
// The top grows unevenly (spheres reach layer 6 or 7 before layer 5 is full, as in the
// reference's own 50-sphere run), so the test asks for what the paper asks: every sphere on
// a node of the one ideal lattice, no node taken twice. Layer fill is printed, not asserted.
TEST(Headline, ThirtyFiveSpheresSitOnTheIdealLatticeNodes) {
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(kD, 12);
  for (const char* seed : {"1", "2", "3"}) {
    NullObserver none;
    const RunResult r =
        run_simulation(prepared(hsp_scenario(35), {{"seed", seed}, {"container.edge", "0.15"}}), none);
    ASSERT_EQ(r.particles, 35);
    EXPECT_EQ(r.status, RunStatus::Settled);
    std::vector<int> occupant(nodes.size(), -1);
    std::vector<int> per_layer(13, 0);
    double worst_d = 0;
    for (const ParticleRecord& p : r.final_snapshot.particles) {
      size_t best = 0;
      for (size_t k = 1; k < nodes.size(); ++k) {
        if ((nodes[k].position_m - p.position_m).norm() < (nodes[best].position_m - p.position_m).norm()) best = k;
      }
      const double off_d = (nodes[best].position_m - p.position_m).norm() / kD;
      worst_d = std::max(worst_d, off_d);
      EXPECT_LT(off_d, 0.05) << "seed " << seed << ": sphere " << p.id << " is " << off_d
                             << " d from the nearest node (layer " << nodes[best].layer << ")";
      EXPECT_EQ(occupant[best], -1) << "seed " << seed << ": node " << best << " holds two spheres";
      occupant[best] = p.id;
      per_layer[nodes[best].layer] += 1;
      if (p.id == 1) {
        EXPECT_EQ(best, 0u) << "the first sphere sits in the apex";
      }
    }
    std::string fill;
    for (int layer = 1; layer <= 12 && per_layer[layer] > 0; ++layer) {
      fill += " " + std::to_string(per_layer[layer]) + "/" + std::to_string(layer * (layer + 1) / 2);
    }
    std::printf("seed %s: worst %.4f d from a node; spheres per layer:%s\n", seed, worst_d, fill.c_str());
  }
}

// Freezing settled spheres far from moving ones changes the cost, not the crystal.
TEST(Freezing, HeadlineCrystalSurvivesFreezing) {
  NullObserver none;
  const RunResult r = run_simulation(
      prepared(hsp_scenario(35), {{"container.edge", "0.15"}, {"solver.freeze", "true"}}), none);
  ASSERT_EQ(r.particles, 35);
  EXPECT_GT(r.freezes, 0);
  const std::vector<LatticeNode> nodes = hsp_fcc_nodes(kD, 12);
  for (const ParticleRecord& p : r.final_snapshot.particles) {
    double best = 1e9;
    for (const LatticeNode& n : nodes) best = std::min(best, (n.position_m - p.position_m).norm() / kD);
    EXPECT_LT(best, 0.05) << "sphere " << p.id;
  }
}

TEST(Determinism, SameSeedSameDumpDifferentSeedDifferentDump) {
  NullObserver none;
  const std::string a = dump_text(run_simulation(prepared(hsp_scenario(12)), none).final_snapshot);
  const std::string b = dump_text(run_simulation(prepared(hsp_scenario(12)), none).final_snapshot);
  EXPECT_EQ(a, b);
  const std::string c = dump_text(run_simulation(prepared(hsp_scenario(12), {{"seed", "2"}}), none).final_snapshot);
  EXPECT_NE(a, c);
}

// What a run writes must not change what it simulates: the freezer's passes keep their own
// schedule while the run is idle, so output events (samples, frames) add nothing to it. A
// trajectory traced from frames is then the run itself (docs/analysis.md, --moves).
TEST(Determinism, OutputsDoNotChangeTheRun) {
  NullObserver none;
  const RunResult a = run_simulation(prepared(hsp_scenario(40)), none);
  const RunResult b = run_simulation(prepared(hsp_scenario(40), {{"output.timeseries_interval", "0.013"},
                                                                 {"output.trajectory_interval", "0.7"},
                                                                 {"output.trajectory_start", "3.3"}}),
                                     none);
  EXPECT_GT(a.freezes, 0);
  EXPECT_GT(a.skipped_s, 1.0) << "the run must be idle for a while for this to test anything";
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.freezes, b.freezes);
  EXPECT_EQ(dump_text(a.final_snapshot), dump_text(b.final_snapshot));
}

TEST(IdleSkipping, SleepingWorldJumpsToTheNextFeedAndSteppingCoversTheRest) {
  NullObserver none;
  const PreparedRun run = prepared(hsp_scenario(6));
  const RunResult r = run_simulation(run, none);
  const double dt = run.spec.solver.timestep_s;
  EXPECT_GT(r.skipped_s, 0.5) << "six drops 0.5 s apart settle in well under 0.5 s each";
  // Every simulated second is either stepped or skipped.
  EXPECT_NEAR(r.steps * dt + r.skipped_s, r.simulated_s, 1e-6);

  // Neither sleeping nor freezing (a frozen body counts as asleep): every step is stepped.
  const RunResult awake =
      run_simulation(prepared(hsp_scenario(6), {{"solver.sleeping", "false"}, {"solver.freeze", "false"}}), none);
  EXPECT_EQ(awake.skipped_s, 0.0);
  EXPECT_NEAR(awake.steps * dt, awake.simulated_s, 1e-6);
  EXPECT_GT(awake.steps, r.steps);
}

TEST(EffectSelection, AnUnnamedEffectCreatesNoWork) {
  NullObserver none;
  const std::vector<Override> no_rolling = {{"materials.default.rolling_friction", "0.0"},
                                            {"container.rolling_friction", "0.0"}};
  const RunResult off = run_simulation(prepared(hsp_scenario(4), no_rolling), none);
  EXPECT_EQ(off.solver.rolling_friction_rows, 0u);
  EXPECT_EQ(std::count(off.effects.begin(), off.effects.end(), "rolling_friction"), 0);
  EXPECT_EQ(std::count(off.effects.begin(), off.effects.end(), "soft_contact"), 0);
  const RunResult on = run_simulation(prepared(hsp_scenario(4)), none);
  EXPECT_GT(on.solver.rolling_friction_rows, 0u);
  EXPECT_EQ(std::count(on.effects.begin(), on.effects.end(), "rolling_friction"), 1);
}

TEST(Timeseries, EgMatchesTheFinalPositionsAndKineticEnergyEndsBelowTheRestSpeed) {
  Collected c;
  const RunResult r = run_simulation(prepared(hsp_scenario(10)), c);
  ASSERT_FALSE(c.rows.empty());
  const TimeseriesRow& last = c.rows.back();
  double eg = 0;
  for (const ParticleRecord& p : r.final_snapshot.particles) eg += p.position_m.z() / kD;
  EXPECT_NEAR(last.eg, eg, 1e-9 * eg);
  EXPECT_EQ(last.particles, 10);
  // The run ends settled: asleep, or every body slower than stop.rest_speed (1 d/s) for
  // stop.rest_time, when its kinetic energy is below that of all of them at that speed.
  EXPECT_EQ(r.status, RunStatus::Settled);
  const double mass_kg = 2500 * kPi / 6 * kD * kD * kD;
  EXPECT_LT(last.kinetic_energy_j, 0.5 * mass_kg * kD * kD * last.particles);
  for (size_t i = 1; i < c.rows.size(); ++i) EXPECT_GE(c.rows[i].t_s, c.rows[i - 1].t_s);
}

TEST(Cubes, DropIntoTheCornerAndComeToRestInside) {
  const std::string toml =
      "[container]\nkind = \"corner\"\nedge = 0.1\n"
      "[particles]\nshape = \"cube\"\ncount = 6\nedge = 0.01\nrounding = 0.001\n"
      "[feed]\ninterval = 0.5\n";
  NullObserver none;
  const PreparedRun run = prepared(toml);
  const RunResult r = run_simulation(run, none);
  ASSERT_EQ(r.particles, 6);
  EXPECT_EQ(r.status, RunStatus::Settled);
  for (const ParticleRecord& p : r.final_snapshot.particles) {
    EXPECT_TRUE(run.container.contains(p.position_m, 0.0)) << "cube " << p.id << " left the corner";
    EXPECT_GT(p.half_extents_m.x(), 0.0);
  }
}

}  // namespace
}  // namespace packsim

namespace packsim {
namespace {

// A state that breaks stops the run (RunStatus::Failed) with the step and the particle, and
// no sample of it reaches the outputs. Validation refuses the settings that make one (an
// absurd gravity), so the spec is prepared sound and then broken, as a solver bug would.
TEST(BrokenState, ANonFiniteStateStopsTheRunNamingTheStepAndParticle) {
  PreparedRun run = prepared(hsp_scenario(3));
  run.spec.gravity_m_per_s2 = 1e308;
  run.spec.output.trajectory_interval_s = 0.001;  // a frame every step: none may show the break
  struct Seen : Collected {
    int broken_frames = 0, frames = 0;
    void on_frame(const Snapshot& s) override {
      ++frames;
      for (const ParticleRecord& p : s.particles) broken_frames += !p.position_m.allFinite();
    }
  } seen;
  const RunResult r = run_simulation(run, seen);
  EXPECT_GT(seen.frames, 0);
  EXPECT_EQ(seen.broken_frames, 0) << "a frame of the broken state was written";
  EXPECT_EQ(r.status, RunStatus::Failed);
  EXPECT_NE(r.failure.find("at step "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("particle 1"), std::string::npos) << r.failure;
  for (const TimeseriesRow& row : seen.rows) {
    EXPECT_TRUE(std::isfinite(row.kinetic_energy_j) && std::isfinite(row.eg)) << "a broken row was written";
  }
}

}  // namespace
}  // namespace packsim
