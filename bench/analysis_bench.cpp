// Analysis throughput on large ideal crystals, in particles per second (one thread unless
// the benchmark's second argument says otherwise).
//   build/bench/bench_analysis --benchmark_counters_tabular=true
// The figure to quote is items_per_second: particles analysed per second of CPU time.
#include <benchmark/benchmark.h>

#include <random>

#include "analysis/adaptive_cna.h"
#include "analysis/hsp_formulas.h"
#include "analysis/ideal_lattice.h"
#include "analysis/overlap_audit.h"
#include "analysis/voronoi_packing.h"
#include "geometry/container_factory.h"
#include "geometry/hsp_lattice.h"

namespace packsim {
namespace {

constexpr double kD = 0.005;

// A cube of FCC unit cells, nearest-neighbour distance d, slightly perturbed so no
// coordinate ties help the tree.
std::vector<Eigen::Vector3d> fcc_block(int cells) {
  const double a = kD * std::sqrt(2.0);
  const Eigen::Vector3d basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0.0, 0.005 * kD);
  std::vector<Eigen::Vector3d> p;
  p.reserve(size_t(4) * cells * cells * cells);
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const auto& b : basis)
          p.push_back(a * (Eigen::Vector3d(i, j, k) + b) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  return p;
}

// The ideal HSP crystal of `layers` layers (N(180) = 988 260 particles), as a Snapshot.
struct HspCrystal {
  ScenarioSpec spec;
  Container container;
  Snapshot packing;
  std::vector<Eigen::Vector3d> centres;
};

HspCrystal hsp_crystal(int layers) {
  ScenarioSpec spec;
  spec.container.kind = ContainerKind::Tetra1;
  spec.container.edge_m = (layers + 4) * kD * std::sqrt(2.0);
  spec.particles.diameter_m = kD;
  HspCrystal c{spec, build_container(spec.container, "."), {}, {}};
  int id = 1;
  for (const LatticeNode& n : hsp_fcc_nodes(kD, layers)) {
    ParticleRecord r;
    r.id = id++;
    r.position_m = n.position_m;
    r.radius_m = kD / 2;
    c.packing.particles.push_back(r);
    c.centres.push_back(n.position_m);
  }
  return c;
}

// range(0): cells per side (20 -> 32 000 particles, 63 -> 1 000 188); range(1): threads.
// Wall time, so the two-thread case shows its real gain.
void BM_AdaptiveCna(benchmark::State& state) {
  const auto p = fcc_block(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(adaptive_cna(p, int(state.range(1))));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(p.size()));
  state.counters["particles"] = double(p.size());
}
BENCHMARK(BM_AdaptiveCna)->Args({20, 1})->Args({63, 1})->Args({63, 2})->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_LatticeFit(benchmark::State& state) {
  const HspCrystal c = hsp_crystal(int(state.range(0)));
  double z_top = 0;
  for (const auto& p : c.centres) z_top = std::max(z_top, p.z());
  for (auto _ : state) {
    const auto lattice = ideal_lattice(c.spec.container, ParticleShape::Sphere, kD, z_top + kD);
    benchmark::DoNotOptimize(fit_lattice(c.centres, *lattice));
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(c.centres.size()));
  state.counters["particles"] = double(c.centres.size());
}
BENCHMARK(BM_LatticeFit)->Arg(45)->Arg(180)->Unit(benchmark::kMillisecond);

void BM_OverlapAudit(benchmark::State& state) {
  const HspCrystal c = hsp_crystal(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(audit_overlaps(c.packing, c.container, kD));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(c.centres.size()));
}
BENCHMARK(BM_OverlapAudit)->Arg(45)->Arg(180)->Unit(benchmark::kMillisecond);

void BM_PackingEfficiency(benchmark::State& state) {
  const HspCrystal c = hsp_crystal(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(hsp_packing_efficiency(c.centres, kD, int(state.range(0))));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(c.centres.size()));
}
BENCHMARK(BM_PackingEfficiency)->Arg(45)->Unit(benchmark::kMillisecond);

void BM_Voronoi(benchmark::State& state) {
  const HspCrystal c = hsp_crystal(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(voronoi_local_packing_fraction(c.packing, c.container));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(c.centres.size()));
}
BENCHMARK(BM_Voronoi)->Arg(45)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace packsim

BENCHMARK_MAIN();
