// bench_scale: wall time per dropped particle as the bed grows, in one run.
// Runs a scenario in-process and timestamps the moment the feed count crosses each multiple
// of --bin, so the cost of particles 1000-2000 and of 14000-15000 come from the same process
// on the same machine load: their ratio is the number docs/performance.md reports, the
// absolute seconds are context. Also prints peak resident memory per particle, and how much
// of it is Bullet's own heap (bullet_heap.h).
#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bullet_heap.h"
#include "io/lammps_dump.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"

namespace {

using Clock = std::chrono::steady_clock;

long peak_rss_kib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // KiB on Linux
}

struct Bin {
  int first = 0, last = 0;  // particles fed
  double wall_s = 0;
  std::int64_t steps = 0;
  long peak_rss_kib = 0;  // of the process when the bin closed
  double bullet_live_mib = 0;    // Bullet's heap then
  double malloc_in_use_mib = 0;  // every live malloc block then (heap and mmap), Bullet's included
};

// Closes a bin each time the number of fed particles reaches the next multiple of `bin`.
class BinTimer : public packsim::RunObserver {
 public:
  explicit BinTimer(int bin) : bin_(bin), start_(Clock::now()), last_(start_) {}

  void on_sample(const packsim::TimeseriesRow& r) override {
    if (r.particles < next_) return;
    close(r.particles, r.steps);
    next_ = (r.particles / bin_ + 1) * bin_;
  }

  void finish(int particles, std::int64_t steps) { close(particles, steps); }
  const std::vector<Bin>& bins() const { return bins_; }
  double total_s() const { return std::chrono::duration<double>(last_ - start_).count(); }

 private:
  void close(int particles, std::int64_t steps) {
    const Clock::time_point now = Clock::now();
    bins_.push_back({first_, particles, std::chrono::duration<double>(now - last_).count(), steps - steps_, peak_rss_kib(),
                     packsim::bench::bullet_heap().live_bytes / 1048576.0,
                     (mallinfo2().uordblks + mallinfo2().hblkhd) / 1048576.0});
    first_ = particles;
    steps_ = steps;
    last_ = now;
  }

  int bin_;
  int next_ = 0, first_ = 0;
  std::int64_t steps_ = 0;
  Clock::time_point start_, last_;
  std::vector<Bin> bins_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Wall time per dropped particle as the bed grows (one run, one process)."};
  std::string scenario;
  std::vector<std::string> sets;
  int bin = 1000;
  std::string dump_path;
  app.add_option("scenario", scenario, "scenario file")->required();
  app.add_option("--set", sets, "KEY=VALUE override, as packsim run");
  app.add_option("--bin", bin, "particles per row")->check(CLI::PositiveNumber);
  app.add_option("--dump", dump_path, "also write the final packing here (LAMMPS dump, for packsim analyze)");
  CLI11_PARSE(app, argc, argv);
  packsim::bench::count_bullet_heap();

  std::vector<packsim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(packsim::parse_override(s));
  const long rss_before_kib = peak_rss_kib();
  const packsim::PreparedRun run = packsim::prepare_run(packsim::read_scenario(scenario, overrides));

  BinTimer timer(bin);
  const packsim::RunResult result = packsim::run_simulation(run, timer);
  timer.finish(result.particles, result.steps);

  std::printf("%-13s %10s %10s %14s %14s %8s %12s %14s %16s\n", "particles", "wall_s", "steps", "ms_per_particle",
              "steps_per_part", "ratio", "peak_rss_MiB", "bullet_heap_MiB", "malloc_in_use_MiB");
  // Ratios are against the bin that starts at `bin` (particles 1000-2000 by default), or the
  // first bin when the run is shorter.
  double reference_ms = 0;
  for (const Bin& b : timer.bins()) {
    if (b.last > b.first && (reference_ms == 0 || b.first == bin)) reference_ms = 1e3 * b.wall_s / (b.last - b.first);
  }
  for (const Bin& b : timer.bins()) {
    const int n = b.last - b.first;
    if (n <= 0) continue;
    const double ms = 1e3 * b.wall_s / n;
    std::printf("%6d-%-6d %10.2f %10lld %14.2f %14.1f %8.2f %12.1f %14.1f %16.1f\n", b.first, b.last, b.wall_s,
                static_cast<long long>(b.steps), ms, double(b.steps) / n, ms / reference_ms, b.peak_rss_kib / 1024.0,
                b.bullet_live_mib, b.malloc_in_use_mib);
  }
  if (!dump_path.empty()) {
    std::ofstream out(dump_path, std::ios::binary);
    packsim::write_lammps_frame(out, result.final_snapshot);
    if (!out) {
      std::fprintf(stderr, "bench_scale: cannot write %s\n", dump_path.c_str());
      return 1;
    }
  }
  const long rss_kib = peak_rss_kib();
  std::printf("total wall %.1f s for %d particles (%s); %lld steps, %.1f s simulated, %.1f s skipped\n",
              timer.total_s(), result.particles, packsim::to_string(result.status),
              static_cast<long long>(result.steps), result.simulated_s, result.skipped_s);
  const double body_steps = double(result.solver.dynamic_body_steps);
  std::printf("%.0f dynamic body-steps (%.1f bodies per step on average): %.2f us of wall per body-step, all costs\n",
              body_steps, body_steps / std::max<std::int64_t>(1, result.steps), 1e6 * timer.total_s() / std::max(1.0, body_steps));
  std::printf("peak resident memory %.1f MiB; %.2f KiB per particle above the %.1f MiB before the run\n",
              rss_kib / 1024.0, double(rss_kib - rss_before_kib) / std::max(1, result.particles),
              rss_before_kib / 1024.0);
  // What packsim holds beyond Bullet: the growth of the process minus Bullet's peak heap (an
  // upper bound on packsim's share: malloc's own per-block overhead is counted as packsim's).
  const packsim::bench::BulletHeap h = packsim::bench::bullet_heap();
  const double n = std::max(1, result.particles);
  std::printf("Bullet's heap: peak %.1f MiB (%.2f KiB per particle), %.1f MiB at the end, %zu allocations\n",
              h.peak_bytes / 1048576.0, h.peak_bytes / 1024.0 / n, h.live_bytes / 1048576.0, h.allocations);
  std::printf("beyond Bullet's heap: %.2f KiB per particle\n",
              (double(rss_kib - rss_before_kib) - h.peak_bytes / 1024.0) / n);
  return 0;
}
