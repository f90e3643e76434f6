// bench_knock: one landing on a bed, repeated over a grid of release points.
// A buried vacancy of the flagship forms when a landing knocks a sphere that has a sphere
// above it sideways into an open node (docs/lab/2026-12-17-flagship-studies.md, "Fourteen seeds, and how the defects form"). This
// program replays such a landing on the bed as it was just before, cut down to the spheres
// near the struck one, so that packsim's rigid contacts and the LIGGGHTS peer's soft ones
// (bench/knock-study) can be asked the same question: how often does the struck sphere move?
//
// The cut: bed spheres within --dynamic-d sizes of the target sphere move; those within a
// further --shell-d stay fixed (frozen colliders); the rest are left out. The cut bed first
// relaxes for --relax seconds, then the projectile is released at rest at each point of an
// N x N grid around --drop, each time on the same relaxed bed, for --time seconds.
// Writes into OUT: region.dump (the cut, with a `dynamic` column), packsim/relaxed.dump,
// packsim/drop_K.dump per release point, drops.csv (K and the release point) and target.txt
// (the target's id in the bed).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "feeders/random_drop_feeder.h"
#include "io/lammps_dump.h"
#include "run/prepare_run.h"
#include "run/run_driver.h"
#include "scenario/scenario_reader.h"
#include "scenario/scenario_spec.h"

namespace {

struct CutSphere {
  packsim::ParticleRecord record;
  bool dynamic = false;
};

std::vector<CutSphere> cut_bed(const packsim::Snapshot& bed, const Eigen::Vector3d& centre, double dynamic_m,
                               double outer_m) {
  std::vector<CutSphere> cut;
  for (const packsim::ParticleRecord& p : bed.particles) {
    const double r = (p.position_m - centre).norm();
    if (r <= outer_m) cut.push_back({p, r <= dynamic_m});
  }
  return cut;
}

packsim::BodySpec sphere_body(const packsim::ScenarioSpec& spec, int type, double radius_m,
                              const Eigen::Vector3d& position_m) {
  const packsim::MaterialSpec& m = spec.materials.at(type - 1);
  packsim::BodySpec b;
  b.shape = packsim::BodyShape::Sphere;
  b.radius_m = radius_m;
  b.mass_kg = packsim::particle_mass_kg(spec.particles, m);
  b.position_m = position_m;
  b.material = packsim::contact_material(m);
  b.type = type;
  return b;
}

// Steps `seconds`; with `trace`, writes per step the time and the position and speed of each
// traced body (a CSV row per body and step).
void step_for(packsim::World& world, double seconds, const std::vector<packsim::BodyId>& traced = {},
              std::ostream* trace = nullptr) {
  const double dt = world.settings().timestep_s;
  const auto steps = static_cast<long>(std::llround(seconds / dt));
  for (long i = 0; i < steps; ++i) {
    world.step();
    if (!trace) continue;
    for (packsim::BodyId id : traced) {
      const packsim::BodyState b = world.state(id);
      *trace << (i + 1) * dt << ',' << id + 1 << ',' << b.position_m.x() << ',' << b.position_m.y() << ','
             << b.position_m.z() << ',' << b.velocity_m_per_s.norm() << '\n';
    }
  }
}

void write_dump(const std::filesystem::path& path, const packsim::World& world, const packsim::Container& container,
                const std::vector<packsim::ExtraColumn>& extra = {}) {
  std::ofstream out(path, std::ios::binary);
  packsim::write_lammps_frame(out, packsim::take_snapshot(world, container, 0, 0.0), extra);
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

Eigen::Vector3d parse_point(const std::string& text) {
  Eigen::Vector3d p;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  if (!(in >> p.x() >> c1 >> p.y() >> c2 >> p.z()) || c1 != ',' || c2 != ',')
    throw CLI::ValidationError("--drop", "expected X,Y,Z in metres, found \"" + text + "\"");
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Replay one landing on a cut-down bed over a grid of release points (bench/knock-study)."};
  std::string scenario, bed_path, drop_text, out_dir;
  std::vector<std::string> sets;
  std::vector<int> trace_ids;
  int target_id = 0, grid = 5;
  double spacing_d = 0.1, dynamic_d = 5.0, shell_d = 1.5, relax_s = 0.3, time_s = 0.7;
  app.add_option("scenario", scenario, "scenario the bed was made with (container, material, solver)")->required();
  app.add_option("--set", sets, "KEY=VALUE override, as packsim run");
  app.add_option("--bed", bed_path, "LAMMPS dump of the bed just before the landing")->required();
  app.add_option("--target", target_id, "id of the struck sphere in the bed")->required();
  app.add_option("--drop", drop_text, "X,Y,Z: release point of the projectile (m), at rest")->required();
  app.add_option("--grid", grid, "N: N x N release points around --drop")->check(CLI::PositiveNumber);
  app.add_option("--spacing-d", spacing_d, "grid spacing, in particle sizes")->check(CLI::NonNegativeNumber);
  app.add_option("--dynamic-d", dynamic_d, "bed spheres this close to the target move (sizes)");
  app.add_option("--shell-d", shell_d, "a further shell of fixed spheres (sizes)");
  app.add_option("--relax", relax_s, "seconds the cut bed settles before the drops");
  app.add_option("--time", time_s, "seconds after each release");
  app.add_option("--trace", trace_ids, "bed ids to trace, with the projectile, step by step (trace_K.csv)")
      ->delimiter(',');
  app.add_option("--out", out_dir, "output folder (must not exist)")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<packsim::Override> overrides;
    for (const std::string& s : sets) overrides.push_back(packsim::parse_override(s));
    const packsim::PreparedRun run = packsim::prepare_run(packsim::read_scenario(scenario, overrides));
    const packsim::ScenarioSpec& spec = run.spec;
    const double size_m = packsim::particle_size_m(spec.particles);
    const Eigen::Vector3d drop = parse_point(drop_text);

    std::ifstream bed_in(bed_path, std::ios::binary);
    if (!bed_in) throw std::runtime_error("cannot read " + bed_path);
    const packsim::Snapshot bed = packsim::read_lammps_dump(bed_in, bed_path).back().snapshot;
    const packsim::ParticleRecord* target = nullptr;
    for (const packsim::ParticleRecord& p : bed.particles)
      if (p.id == target_id) target = &p;
    if (!target) throw std::runtime_error(bed_path + ": no particle with id " + std::to_string(target_id));
    const std::vector<CutSphere> cut =
        cut_bed(bed, target->position_m, dynamic_d * size_m, (dynamic_d + shell_d) * size_m);

    if (std::filesystem::exists(out_dir)) throw std::runtime_error(out_dir + " exists; give a new folder");
    std::filesystem::create_directories(std::filesystem::path(out_dir) / "packsim");

    // The cut bed, relaxed once; every drop starts from this state.
    packsim::World world(packsim::world_settings(spec));
    packsim::add_container_walls(world, run.container, spec.container);
    packsim::ExtraColumn dynamic_column{"dynamic", {}}, bed_id_column{"bed_id", {}};
    for (const CutSphere& s : cut) {
      const packsim::BodyId id = world.add_body(sphere_body(spec, s.record.type, s.record.radius_m, s.record.position_m));
      if (!s.dynamic) world.freeze(id);
      dynamic_column.values.push_back(s.dynamic);
      bed_id_column.values.push_back(s.record.id);
    }
    write_dump(std::filesystem::path(out_dir) / "region.dump", world, run.container, {dynamic_column, bed_id_column});
    step_for(world, relax_s);
    write_dump(std::filesystem::path(out_dir) / "packsim" / "relaxed.dump", world, run.container);
    const std::string relaxed = world.save_state();
    std::ofstream(std::filesystem::path(out_dir) / "target.txt") << target_id << "\n";

    // The traced bed spheres' bodies: the cut's bodies are numbered in cut order.
    std::vector<packsim::BodyId> traced_bed;
    for (int bed_id : trace_ids)
      for (std::size_t c = 0; c < cut.size(); ++c)
        if (cut[c].record.id == bed_id) traced_bed.push_back(static_cast<packsim::BodyId>(c));

    std::ofstream drops(std::filesystem::path(out_dir) / "drops.csv");
    drops << "k,dx_d,dy_d,x_m,y_m,z_m\n";
    int k = 0;
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j, ++k) {
        const double dx_d = (i - 0.5 * (grid - 1)) * spacing_d, dy_d = (j - 0.5 * (grid - 1)) * spacing_d;
        const Eigen::Vector3d release = drop + size_m * Eigen::Vector3d(dx_d, dy_d, 0);
        packsim::World w(packsim::world_settings(spec));
        packsim::add_container_walls(w, run.container, spec.container);
        w.restore_state(relaxed);
        const packsim::BodyId projectile = w.add_body(sphere_body(spec, 1, target->radius_m, release));
        std::vector<packsim::BodyId> traced{projectile};
        traced.insert(traced.end(), traced_bed.begin(), traced_bed.end());
        std::ofstream trace;
        if (!trace_ids.empty()) {
          trace.open(std::filesystem::path(out_dir) / "packsim" / ("trace_" + std::to_string(k) + ".csv"));
          trace << "t_s,id,x_m,y_m,z_m,speed_m_per_s\n";
          trace.precision(9);
        }
        step_for(w, time_s, traced, trace_ids.empty() ? nullptr : &trace);
        write_dump(std::filesystem::path(out_dir) / "packsim" / ("drop_" + std::to_string(k) + ".dump"), w,
                   run.container);
        char row[160];
        std::snprintf(row, sizeof row, "%d,%.3f,%.3f,%.9g,%.9g,%.9g\n", k, dx_d, dy_d, release.x(), release.y(),
                      release.z());
        drops << row;
      }
    }
    std::printf("%zu spheres in the cut (%d moving), %d drops written to %s\n", cut.size(),
                static_cast<int>(std::count_if(cut.begin(), cut.end(), [](const CutSphere& s) { return s.dynamic; })),
                k, out_dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_knock: %s\n", e.what());
    return 2;
  }
  return 0;
}
