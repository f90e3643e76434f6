// AlignmentTracker: dice over time (the paper's Fig. 5). Every output.alignment_every
// batches, just before the next die is fed, the packing is analysed as at the end of the run
// (analyze_packing) and
//   alignment.csv       one row per sample: aligned fractions, on-node fraction, vacancies, P4;
//   dice_alignment.csv  one row per die per sample: its misorientation and node distance;
// are appended (flushed row by row, so an interrupted run leaves whole rows). At the end
// healing.csv lists the events, and summary.json gets an "alignment_over_time" object.
//
// A die is "in the crystal" when it is within 10 deg of the lattice frame and, where the
// container defines a lattice (the corner), within 0.1 edge of a node: the on_node criterion
// of the final analysis. A die is first looked at one sample after it was fed, i.e. a feed
// interval after its release. An event is a change between two samples of a die that was at
// rest (speed below stop.rest_speed) at the first of them:
//   healed       out of the crystal at rest, in it at the next sample (the paper: a defect in
//                the outer layer healed by the next dice landing);
//   knocked_out  in the crystal at rest, out of it at the next sample.
// A die still tumbling at a sample (a hard throw) and aligned later is no event: it landed late.
#pragma once

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/packing_analysis.h"
#include "geometry/container.h"
#include "run/run_driver.h"
#include "scenario/scenario_spec.h"

namespace packsim {

struct DieSample {
  int id = 0;
  double misorientation_deg = 0;
  double node_distance_edge = -1;  // -1 when the container defines no lattice
  bool in_crystal = false;
  double speed_m_per_s = 0;
  bool at_rest = false;  // speed below stop.rest_speed (kept as a flag: a resume replays it exactly)
};

struct AlignmentEvent {
  int id = 0;
  bool healed = true;  // false: knocked out
  double t_before_s = 0, t_after_s = 0;
  DieSample before, after;
};

class AlignmentTracker : public RunObserver {
 public:
  // Creates alignment.csv and dice_alignment.csv in the run directory `dir` (which exists);
  // when `resuming`, leaves them for on_resume to cut back and reopen.
  AlignmentTracker(std::string dir, const ScenarioSpec& spec, const Container& container, bool resuming);
  void on_batch(const Snapshot& packing) override;
  // Cuts both files back to the samples taken before `t_s` and rebuilds the state from them.
  void on_resume(int render_frames, double t_s) override;
  // Takes the last sample (the final packing, with the run's analysis of it) and writes
  // healing.csv.
  void finish(const Snapshot& final_packing, const PackingAnalysis& final_analysis);
  nlohmann::json summary_json() const;
  const std::vector<AlignmentEvent>& events() const { return events_; }

 private:
  void record(const Snapshot& packing, const PackingAnalysis& analysis);
  void sample(double t_s, const std::vector<DieSample>& dice);

  std::string dir_;
  const ScenarioSpec& spec_;
  const Container& container_;
  std::ofstream fractions_, dice_;
  std::map<int, DieSample> last_;  // each die at the previous sample
  double last_t_s_ = 0;
  std::vector<AlignmentEvent> events_;
  int samples_ = 0;
};

}  // namespace packsim
