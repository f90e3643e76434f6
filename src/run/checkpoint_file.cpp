#include "run/checkpoint_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace packsim {

namespace {
// The format's version: raised whenever a section changes, so an older file is refused
// with a reason instead of failing inside a section.
constexpr const char* kFormat = "packsim-checkpoint";
constexpr int kFormatVersion = 2;
}

std::string checkpoint_path(const std::string& run_dir) { return run_dir + "/checkpoint.txt"; }

void write_checkpoint(const std::string& run_dir, const CheckpointFile& c) {
  std::ostringstream out;
  out << kFormat << " " << kFormatVersion << "\n"
      << "program " << c.program_version << "\n"
      << "bullet " << c.bullet_precision << "\n"
      << "timeseries_bytes " << c.timeseries_bytes << "\n"
      << "trajectory_bytes " << c.trajectory_bytes << "\n";
  char wall[40];
  std::snprintf(wall, sizeof wall, "%a", c.wall_seconds);
  out << "wall_seconds " << wall << "\n" << c.state;
  write_file_atomically(checkpoint_path(run_dir), out.str());
}

CheckpointFile read_checkpoint(const std::string& run_dir) {
  const std::string path = checkpoint_path(run_dir);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("no checkpoint '" + path + "': the run wrote none (output.checkpoint_every, output.checkpoint_interval)");
  auto field = [&](const char* name) {
    std::string key, value;
    if (!(in >> key >> value) || key != name) throw std::runtime_error(path + ": expected '" + name + " VALUE'");
    return value;
  };
  std::string format;
  int version = 0;
  if (!(in >> format >> version) || format != kFormat) throw std::runtime_error(path + ": not a packsim checkpoint");
  if (version != kFormatVersion) {
    throw std::runtime_error(path + ": checkpoint format " + std::to_string(version) + ", but this packsim reads format " +
                             std::to_string(kFormatVersion) + ": the run cannot be continued, start it again");
  }
  CheckpointFile c;
  c.program_version = field("program");
  c.bullet_precision = field("bullet");
  c.timeseries_bytes = std::stoll(field("timeseries_bytes"));
  c.trajectory_bytes = std::stoll(field("trajectory_bytes"));
  c.wall_seconds = std::strtod(field("wall_seconds").c_str(), nullptr);
  in.get();  // the newline that ends the header
  std::ostringstream rest;
  rest << in.rdbuf();
  c.state = rest.str();
  return c;
}

}  // namespace packsim
