#include "run/sweep_command.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "run/run_command.h"
#include "run/run_lock.h"
#include "scenario/diagnostics.h"

namespace packsim {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(SourceLoc{where, 0, 0, ""}, key, sentence);
  throw InputError{d};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

enum class PointState { New, Started, Resumable, Done };

// An interrupted run keeps its checkpoint (and has a summary saying "interrupted").
PointState state_of(const CampaignPoint& p) {
  if (!fs::exists(p.dir)) return PointState::New;
  if (fs::exists(p.dir + "/checkpoint.txt")) return PointState::Resumable;
  if (fs::exists(p.dir + "/summary.json")) {
    try {
      const nlohmann::json s = nlohmann::json::parse(read_text(p.dir + "/summary.json"));
      if (s.value("status", "") != "interrupted") return PointState::Done;
    } catch (const nlohmann::json::exception&) {
    }
  }
  return PointState::Started;
}

// Resolved once: a rebuild while a sweep runs replaces the file, and /proc/self/exe then
// names "... (deleted)"; the path itself still holds a packsim to start.
const std::string& self_program() {
  static const std::string path = fs::read_symlink("/proc/self/exe").string();
  return path;
}

std::vector<std::string> run_arguments(const Campaign& c, const CampaignPoint& p, PointState state) {
  if (state == PointState::Resumable) return {self_program(), "run", "--resume", p.dir};
  std::vector<std::string> args = {self_program(), "run", c.scenario_path, "--out", p.dir};
  if (state == PointState::Started) args.push_back("--force");  // only ever replaces what packsim wrote
  for (const Override& o : c.overrides(p)) {
    args.push_back("--set");
    args.push_back(o.key + "=" + o.value);
  }
  return args;
}

pid_t launch(const std::vector<std::string>& args, const std::string& log_path) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a run: ") + std::strerror(errno));
  if (pid == 0) {
    // A run dies with its sweep, however the sweep ends (SIGKILL too): SIGTERM stops it as
    // Ctrl-C does, resumable, instead of leaving an orphan writing the point's folder.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(kExitInterrupted);  // the sweep ended before prctl
    const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDONLY);
    if (log >= 0) {
      dup2(log, STDOUT_FILENO);
      dup2(log, STDERR_FILENO);
    }
    if (null >= 0) dup2(null, STDIN_FILENO);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    std::fprintf(stderr, "packsim sweep: cannot start %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  return pid;
}

// A point folder still being written (by a run of an earlier sweep that is stopping) is
// waited for, so that its state is known and no two runs ever write one folder.
void wait_for_earlier_writers(const Campaign& c, const std::optional<int>& only, const std::atomic<bool>& interrupt) {
  for (const CampaignPoint& p : c.points) {
    if (only && p.index != *only) continue;
    bool said = false;
    while (const long pid = run_directory_writer(p.dir)) {
      if (interrupt.load()) return;
      if (!said) {
        std::printf("point %04d is still being written by process %ld; waiting for it to end\n", p.index, pid);
        std::fflush(stdout);
        said = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

std::string describe(const CampaignPoint& p) {
  std::string s;
  for (const Override& o : p.varied) s += o.key + "=" + o.value + ", ";
  return s + "seed=" + std::to_string(p.seed);
}

// What the grid is, so that a second sweep into the same folder is the same campaign.
std::string signature(const Campaign& c) {
  std::ostringstream s;
  s << "packsim campaign\nscenario " << fs::absolute(c.scenario_path).lexically_normal().string() << "\n";
  for (const Override& o : c.fixed) s << "set " << o.key << " = " << o.value << "\n";
  for (const CampaignPoint& p : c.points) s << "point " << p.index << ": " << describe(p) << "\n";
  return s.str();
}

void prepare_out_dir(const Campaign& c) {
  const std::string sig_path = c.out_dir + "/campaign.txt";
  const std::string sig = signature(c);
  if (fs::exists(c.out_dir)) {
    if (!fs::exists(sig_path)) {
      if (!fs::is_empty(c.out_dir)) {
        bad(c.out_dir, "--out", "'" + c.out_dir + "' exists and holds no packsim campaign; choose another --out");
      }
    } else if (read_text(sig_path) != sig) {
      bad(sig_path, "--out", "'" + c.out_dir + "' holds another campaign (another scenario, grid or seeds); "
                             "choose another --out");
    }
  }
  fs::create_directories(c.out_dir + "/points");
  fs::create_directories(c.out_dir + "/logs");
  if (!fs::exists(sig_path)) write_file_atomically(sig_path, sig);
}

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char ch : v) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string json_cell(const nlohmann::json& j) {
  if (j.is_null()) return "";
  if (j.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", j.get<double>());
    return buf;
  }
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

const char* const kMeasures[] = {"interior_fcc_fraction", "complete_layers", "vacancies", "defect_percent",
                                 "lattice_within_0_05d", "packing_efficiency_deep", "eg_fraction",
                                 "aligned_fraction_5deg", "aligned_fraction_10deg", "on_node_fraction",
                                 "cubatic_p4", "bulk_solid_fraction", "max_overlap_d", "escaped"};

std::string slurm_script(const SweepOptions& o, const Campaign& c) {
  auto quote = [](const std::string& s) {
    std::string out = "'";
    for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
  };
  std::string args = quote(self_program()) + " sweep";
  if (o.campaign_path) {
    args += " " + quote(fs::absolute(*o.campaign_path).string());
  } else {
    args += " " + quote(fs::absolute(*o.scenario_path).string());
    for (const std::string& v : o.vary) args += " --vary " + quote(v);
    if (o.seeds > 0) args += " --seeds " + std::to_string(o.seeds);
  }
  for (const std::string& s : o.sets) args += " --set " + quote(s);
  args += " --out " + quote(fs::absolute(c.out_dir).string());
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# packsim sweep as a Slurm job array: task i runs campaign point i (" << c.points.size() << " points).\n"
    << "# Submit:  sbatch " << fs::path(*o.emit_slurm).filename().string() << "\n"
    << "# Then, when every task has finished, merge their results into one table:\n"
    << "#   " << args << " --collect\n"
    << "#SBATCH --job-name=packsim-sweep\n"
    << "#SBATCH --array=0-" << (c.points.size() - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << fs::absolute(c.out_dir).string() << "/logs/slurm-%A_%a.out\n"
    << "set -euo pipefail\n"
    << "exec " << args << " --point \"${SLURM_ARRAY_TASK_ID:?run as a Slurm array task, or set it}\"\n";
  return s.str();
}

Campaign campaign_of(const SweepOptions& o) {
  if (o.campaign_path && o.scenario_path) bad("sweep", "", "give a campaign file or a scenario with --vary, not both");
  std::vector<Override> sets;
  for (const std::string& s : o.sets) sets.push_back(parse_override(s));
  Campaign c;
  if (o.campaign_path) {
    if (!o.vary.empty() || o.seeds > 0) bad(*o.campaign_path, "--vary", "--vary and --seeds belong in the campaign file");
    c = read_campaign(*o.campaign_path, sets);
    if (o.out) {
      for (CampaignPoint& p : c.points) p.dir = (fs::path(*o.out) / fs::relative(p.dir, c.out_dir)).string();
      c.out_dir = *o.out;
    }
  } else if (o.scenario_path) {
    c = campaign_from_arguments(*o.scenario_path, o.vary, o.seeds, o.out.value_or(""), sets);
  } else {
    bad("sweep", "", "expected a campaign file, or a scenario with --vary KEY=v1,v2 and --seeds K");
  }
  return c;
}

}  // namespace

std::string sweep_table_csv(const Campaign& c) {
  std::ostringstream t;
  t << "point";
  for (const std::string& k : c.vary_keys) t << "," << csv_field(k);
  t << ",seed,status,exit_status,particles,simulated_s,steps,wall_s";
  for (const char* m : kMeasures) t << "," << m;
  t << ",dir\n";
  for (const CampaignPoint& p : c.points) {
    t << p.index;
    for (const Override& o : p.varied) t << "," << csv_field(o.value);
    t << "," << p.seed;
    nlohmann::json s;
    if (state_of(p) == PointState::Done) s = nlohmann::json::parse(read_text(p.dir + "/summary.json"));
    if (s.is_null()) {
      t << ",not finished,,,,,";
      for (size_t i = 0; i < std::size(kMeasures); ++i) t << ",";
    } else {
      t << "," << json_cell(s["status"]) << "," << json_cell(s["exit_status"]) << "," << json_cell(s["particles"]) << ","
        << json_cell(s["simulated_seconds"]) << "," << json_cell(s["steps"]) << "," << json_cell(s["wall_seconds"]);
      const nlohmann::json& a = s["analysis"];
      for (const char* m : kMeasures) t << "," << (a.contains(m) ? json_cell(a[m]) : "");
    }
    t << "," << csv_field(p.dir) << "\n";
  }
  return t.str();
}

int sweep_command(const SweepOptions& o, const std::atomic<bool>& interrupt) {
  self_program();
  const Campaign c = campaign_of(o);
  if (c.points.empty()) bad("sweep", "", "the campaign has no points");
  if (o.point && (*o.point < 0 || *o.point >= int(c.points.size()))) {
    bad("--point", "--point", "expected a point 0 ... " + std::to_string(c.points.size() - 1) + " (got " +
                                  std::to_string(*o.point) + ")");
  }
  if (o.jobs < 1) bad("--jobs", "--jobs", "expected at least 1 (got " + std::to_string(o.jobs) + ")");
  if (o.emit_slurm) {
    if (fs::exists(*o.emit_slurm) && !o.force) bad(*o.emit_slurm, "--emit-slurm", "'" + *o.emit_slurm + "' exists; use --force to replace it");
    check_campaign(c);
    prepare_out_dir(c);
    write_file_atomically(*o.emit_slurm, slurm_script(o, c));
    fs::permissions(*o.emit_slurm, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec, fs::perm_options::add);
    std::printf("wrote %s: a Slurm array of %zu tasks into %s/ (sbatch %s; then the same sweep with --collect)\n",
                o.emit_slurm->c_str(), c.points.size(), c.out_dir.c_str(), o.emit_slurm->c_str());
    return kExitOk;
  }
  if (!o.collect) {
    check_campaign(c);  // every point can run, before any does
    prepare_out_dir(c);
  } else if (!fs::exists(c.out_dir + "/campaign.txt")) {
    bad(c.out_dir, "--collect", "'" + c.out_dir + "' holds no packsim campaign to collect");
  }

  if (!o.collect) wait_for_earlier_writers(c, o.point, interrupt);
  std::vector<const CampaignPoint*> todo;
  for (const CampaignPoint& p : c.points) {
    if (o.point && p.index != *o.point) continue;
    if (!o.collect && state_of(p) != PointState::Done) todo.push_back(&p);
  }
  const size_t skipped = (o.point ? 1 : c.points.size()) - todo.size();
  if (!o.collect && skipped > 0) std::printf("%zu point(s) already finished, not run again\n", skipped);

  std::map<pid_t, const CampaignPoint*> running;
  size_t next = 0, finished = 0;
  int failures = 0;
  bool stopping = false;
  while (next < todo.size() || !running.empty()) {
    if (interrupt.load() && !stopping) {
      stopping = true;  // the runs stop at their next step, consistent and resumable
      for (const auto& [pid, p] : running) kill(pid, SIGINT);
    }
    while (!stopping && next < todo.size() && int(running.size()) < o.jobs) {
      const CampaignPoint& p = *todo[next++];
      char log[32];
      std::snprintf(log, sizeof log, "/logs/%04d.log", p.index);
      running[launch(run_arguments(c, p, state_of(p)), c.out_dir + log)] = &p;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for runs: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const CampaignPoint& p = *it->second;
    running.erase(it);
    ++finished;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != kExitOk && code != kExitInterrupted) ++failures;
    std::printf("[%zu/%zu] point %04d (%s): %s\n", finished, todo.size(), p.index, describe(p).c_str(),
                code == kExitOk ? "done" : code == kExitInterrupted ? "interrupted (resumable)" : ("failed, exit " + std::to_string(code) + ", see logs/").c_str());
    std::fflush(stdout);
  }

  if (!o.point) {
    write_file_atomically(c.out_dir + "/table.csv", sweep_table_csv(c));
    std::printf("table: %s/table.csv (%zu points)\n", c.out_dir.c_str(), c.points.size());
  }
  if (stopping) return kExitInterrupted;
  return failures > 0 ? kExitInternal : kExitOk;
}

}  // namespace packsim
