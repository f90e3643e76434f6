// Fuzz target: a LAMMPS text dump, read and analysed as `packsim analyze --dump` does.
// Expected outcomes: the frames, or std::runtime_error whose message starts "fuzz.dump:LINE: "
// (the CLI turns that into a located error). Findings: any other exception, a crash, a hang,
// a sanitizer report, frames that do not read back exactly as written (dumps carry 17
// digits), and an analysis or its outputs that fail on a frame the reader accepted.
#include <cctype>
#include <sstream>
#include <string>

#include "analysis/packing_analysis.h"
#include "fuzz_support.h"
#include "io/lammps_dump.h"
#include "run/prepare_run.h"
#include "scenario/scenario_reader.h"

namespace {

using namespace packsim;

// The two shapes' example setups (scenarios/hsp-spheres.toml, scenarios/box-dice.toml),
// small; a frame is analysed against one of them as a user may pair any dump and scenario.
const PreparedRun& prepared(bool dice) {
  static const PreparedRun spheres = prepare_run(read_scenario_text(R"(
[container]
kind = "tetra1"
edge = 0.05
[particles]
count = 20
diameter = 0.005
)", "spheres.toml"));
  static const PreparedRun cubes = prepare_run(read_scenario_text(R"(
[container]
kind = "box"
size = [0.08, 0.08, 0.1]
[particles]
shape = "cube"
count = 20
edge = 0.016
rounding = 0.0016
)", "dice.toml"));
  return dice ? cubes : spheres;
}

// "fuzz.dump:12: ..." as the reader promises.
bool located(const std::string& what) {
  const std::string prefix = "fuzz.dump:";
  if (what.rfind(prefix, 0) != 0) return false;
  std::size_t i = prefix.size();
  const std::size_t digits = i;
  while (i < what.size() && std::isdigit(static_cast<unsigned char>(what[i]))) ++i;
  return i > digits && what.compare(i, 2, ": ") == 0;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  bool same = a.step == b.step && a.box_lo_m == b.box_lo_m && a.box_hi_m == b.box_hi_m &&
              a.particles.size() == b.particles.size();
  for (std::size_t i = 0; same && i < a.particles.size(); ++i) {
    const ParticleRecord &p = a.particles[i], &q = b.particles[i];
    same = p.id == q.id && p.type == q.type && p.position_m == q.position_m &&
           p.orientation.coeffs() == q.orientation.coeffs() && p.radius_m == q.radius_m &&
           p.half_extents_m == q.half_extents_m;
  }
  if (!same) fuzz::finding("a frame does not read back as it was written");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(fuzz::as_text(data, size));
  std::vector<DumpFrame> frames;
  try {
    frames = read_lammps_dump(in, "fuzz.dump");
  } catch (const std::runtime_error& e) {
    if (!located(e.what())) fuzz::finding(std::string("an error without its location: ") + e.what());
    return 0;
  }
  for (const DumpFrame& frame : frames) {
    // Written with its extra columns and read back: the same frame.
    std::vector<ExtraColumn> extra;
    for (const std::string& name : frame.extra_order) extra.push_back({name, frame.extra.at(name)});
    std::stringstream out;
    write_lammps_frame(out, frame.snapshot, extra);
    std::vector<DumpFrame> back;
    try {
      back = read_lammps_dump(out, "fuzz.dump");
    } catch (const std::runtime_error& e) {
      fuzz::finding(std::string("a frame that was read does not read back: ") + e.what());
    }
    if (back.size() != 1 || back[0].extra != frame.extra || back[0].extra_order != frame.extra_order)
      fuzz::finding("a frame's extra columns do not read back");
    expect_same(frame.snapshot, back[0].snapshot);

    // What `packsim analyze --dump` does with the frame (empty frames are refused before).
    if (frame.snapshot.particles.empty()) continue;
    const PreparedRun& run = prepared(frame.snapshot.step % 2 != 0);
    const PackingAnalysis a = analyze_packing(frame.snapshot, run.spec, run.container);
    (void)analysis_json(a).dump();
    (void)fcc_vs_height_csv(a);
    std::ostringstream labelled;
    write_lammps_frame(labelled, frame.snapshot, analysis_columns(a));
  }
  return 0;
}
