#include "run/alignment_tracker.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "analysis/packing_analysis.h"
#include "io/atomic_file.h"

namespace packsim {

namespace {

constexpr const char* kFractionsHeader = "t_s,dice,aligned_5deg,aligned_10deg,on_node,vacancies,cubatic_p4,out_of_crystal\n";
constexpr const char* kDiceHeader = "t_s,id,misorientation_deg,node_distance_edge,in_crystal,speed_m_per_s,at_rest\n";
constexpr double kAlignedDeg = 10.0;     // the on_node criterion of analyze_cube_alignment
constexpr double kOnNodeEdges = 0.1;

std::string path_in(const std::string& dir, const char* name) { return dir + "/" + name; }

std::ofstream open_for_append(const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::app);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return f;
}

// %.17g: times read back compare exactly with the loop's own doubles (resume cuts at one).
std::string time_text(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", t_s);
  return buf;
}

// The rows of a CSV file (header first) whose first field is a time before `t_s`.
std::vector<std::string> rows_before(const std::string& path, double t_s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot resume: '" + path + "' is missing");
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (rows.empty()) {
      rows.push_back(line);  // header
      continue;
    }
    // A row cut short by a kill has no newline and too few fields: std::stod still reads
    // its time, so check the field count too.
    const size_t fields = size_t(std::count(line.begin(), line.end(), ',')) + 1;
    const size_t expected = size_t(std::count(rows[0].begin(), rows[0].end(), ',')) + 1;
    if (fields != expected || std::stod(line) >= t_s) break;
    rows.push_back(line);
  }
  return rows;
}

std::string joined(const std::vector<std::string>& rows) {
  std::string text;
  for (const std::string& r : rows) text += r + "\n";
  return text;
}

std::string event_row(const AlignmentEvent& e) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "%d,%s,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g\n", e.id, e.healed ? "healed" : "knocked_out",
                e.t_before_s, e.t_after_s, e.before.misorientation_deg, e.after.misorientation_deg,
                e.before.node_distance_edge, e.after.node_distance_edge);
  return buf;
}

}  // namespace

AlignmentTracker::AlignmentTracker(std::string dir, const ScenarioSpec& spec, const Container& container, bool resuming)
    : dir_(std::move(dir)), spec_(spec), container_(container) {
  if (resuming) return;
  write_file_atomically(path_in(dir_, "alignment.csv"), kFractionsHeader);
  write_file_atomically(path_in(dir_, "dice_alignment.csv"), kDiceHeader);
  fractions_ = open_for_append(path_in(dir_, "alignment.csv"));
  dice_ = open_for_append(path_in(dir_, "dice_alignment.csv"));
}

void AlignmentTracker::on_batch(const Snapshot& packing) {
  record(packing, analyze_packing(packing, spec_, container_));
}

void AlignmentTracker::record(const Snapshot& packing, const PackingAnalysis& a) {
  std::vector<DieSample> dice(packing.particles.size());
  for (size_t i = 0; i < dice.size(); ++i) {
    DieSample& d = dice[i];
    d.id = packing.particles[i].id;
    d.misorientation_deg = a.misorientation_deg.at(i);
    if (a.has_lattice) d.node_distance_edge = a.node_distance_d.at(i);
    d.in_crystal = d.misorientation_deg <= kAlignedDeg && (!a.has_lattice || d.node_distance_edge <= kOnNodeEdges);
    d.speed_m_per_s = packing.particles[i].speed_m_per_s;
    d.at_rest = d.speed_m_per_s < spec_.stop.rest_speed_m_per_s.value();
  }
  int out = 0;
  for (const DieSample& d : dice) out += d.in_crystal ? 0 : 1;

  char row[256];
  std::snprintf(row, sizeof row, ",%d,%.6g,%.6g,%.6g,%d,%.6g,%d\n", a.particles, a.aligned_fraction_5deg,
                a.aligned_fraction_10deg, a.on_node_fraction, a.vacancies, a.cubatic_p4, out);
  fractions_ << time_text(packing.time_s) << row << std::flush;
  std::ostringstream rows;
  for (const DieSample& d : dice) {
    char line[160];
    std::snprintf(line, sizeof line, ",%d,%.6g,%.6g,%d,%.6g,%d\n", d.id, d.misorientation_deg, d.node_distance_edge,
                  d.in_crystal ? 1 : 0, d.speed_m_per_s, d.at_rest ? 1 : 0);
    rows << time_text(packing.time_s) << line;
  }
  dice_ << rows.str() << std::flush;  // one write per sample: a kill leaves at most one cut row
  sample(packing.time_s, dice);
}

void AlignmentTracker::sample(double t_s, const std::vector<DieSample>& dice) {
  std::map<int, DieSample> now;
  for (const DieSample& d : dice) {
    now[d.id] = d;
    const auto before = last_.find(d.id);
    if (before == last_.end() || before->second.in_crystal == d.in_crystal) continue;
    if (!before->second.at_rest) continue;  // still moving: it landed late, nothing healed
    events_.push_back({d.id, d.in_crystal, last_t_s_, t_s, before->second, d});
  }
  last_ = std::move(now);
  last_t_s_ = t_s;
  ++samples_;
}

void AlignmentTracker::on_resume(int /*render_frames*/, double t_s) {
  const std::vector<std::string> fractions = rows_before(path_in(dir_, "alignment.csv"), t_s);
  const std::vector<std::string> dice = rows_before(path_in(dir_, "dice_alignment.csv"), t_s);
  write_file_atomically(path_in(dir_, "alignment.csv"), joined(fractions));
  write_file_atomically(path_in(dir_, "dice_alignment.csv"), joined(dice));
  fractions_ = open_for_append(path_in(dir_, "alignment.csv"));
  dice_ = open_for_append(path_in(dir_, "dice_alignment.csv"));

  // Replay the kept samples: the same events and the same last state as the run had.
  std::vector<DieSample> group;
  double group_t = 0;
  for (size_t r = 1; r < dice.size(); ++r) {
    std::istringstream in(dice[r]);
    std::string field;
    std::getline(in, field, ',');
    const double row_t = std::stod(field);
    if (!group.empty() && row_t != group_t) {
      sample(group_t, group);
      group.clear();
    }
    group_t = row_t;
    DieSample d;
    char comma = 0;
    int flag = 0, rest = 0;
    in >> d.id >> comma >> d.misorientation_deg >> comma >> d.node_distance_edge >> comma >> flag >> comma >>
        d.speed_m_per_s >> comma >> rest;
    d.in_crystal = flag != 0;
    d.at_rest = rest != 0;
    group.push_back(d);
  }
  if (!group.empty()) sample(group_t, group);
}

void AlignmentTracker::finish(const Snapshot& final_packing, const PackingAnalysis& final_analysis) {
  if (final_packing.time_s > last_t_s_ || samples_ == 0) record(final_packing, final_analysis);
  fractions_.close();
  dice_.close();
  std::string text = "id,event,t_before_s,t_after_s,misorientation_before_deg,misorientation_after_deg,"
                     "node_distance_before_edge,node_distance_after_edge\n";
  for (const AlignmentEvent& e : events_) text += event_row(e);
  write_file_atomically(path_in(dir_, "healing.csv"), text);
}

nlohmann::json AlignmentTracker::summary_json() const {
  int healed = 0, knocked_out = 0;
  for (const AlignmentEvent& e : events_) (e.healed ? healed : knocked_out) += 1;
  int in_crystal = 0;
  for (const auto& [id, d] : last_) in_crystal += d.in_crystal ? 1 : 0;
  nlohmann::json j;
  j["samples"] = samples_;
  j["every_batches"] = spec_.output.alignment_every;
  j["healed_events"] = healed;
  j["knocked_out_events"] = knocked_out;
  j["in_crystal_fraction"] = last_.empty() ? 0.0 : double(in_crystal) / double(last_.size());
  j["criterion"] = "misorientation <= 10 deg and, with a lattice, node distance <= 0.1 edge";
  return j;
}

}  // namespace packsim
