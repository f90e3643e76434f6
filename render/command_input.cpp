#include "render/command_input.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenario/scenario_reader.h"

namespace packsim::render {

namespace fs = std::filesystem;

void bad_input(const std::string& where, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(SourceLoc{where, 0, 0, ""}, "", sentence);
  throw InputError{d};
}

std::vector<DumpFrame> read_dump_frames(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || fs::is_directory(path)) {
    bad_input(path, std::string("cannot read the packing (expected a LAMMPS text dump): ") +
                        (fs::exists(path) ? (fs::is_directory(path) ? "it is a directory" : std::strerror(errno))
                                          : "no such file"));
  }
  std::vector<DumpFrame> frames;
  try {
    frames = read_lammps_dump(in, path);
  } catch (const std::runtime_error& e) {
    // The reader says "path:line: what"; keep the line as the location.
    const std::string what = e.what();
    SourceLoc where{path, 0, 0, ""};
    std::string sentence = what;
    if (what.rfind(path + ":", 0) == 0) {
      const std::size_t colon = what.find(':', path.size() + 1);
      if (colon != std::string::npos) {
        where.line = std::atoi(what.substr(path.size() + 1, colon - path.size() - 1).c_str());
        sentence = what.substr(std::min(what.size(), colon + 2));
      }
    }
    Diagnostics d;
    d.error_sentence(where, "", sentence);
    throw InputError{d};
  }
  if (frames.empty()) bad_input(path, "expected a LAMMPS text dump with at least one frame (found none)");
  return frames;
}

DumpFrame read_dump_frame(const std::string& path, int index) {
  std::vector<DumpFrame> frames = read_dump_frames(path);
  const int n = static_cast<int>(frames.size());
  const int i = index < 0 ? n + index : index;
  if (i < 0 || i >= n) {
    bad_input(path, "--frame " + std::to_string(index) + " is out of range: the dump has " + std::to_string(n) +
                        " frame" + (n == 1 ? "" : "s") + " (0 ... " + std::to_string(n - 1) + ", or -1 for the last)");
  }
  return std::move(frames[i]);
}

std::optional<PreparedRun> scenario_for_dump(const std::string& dump_path, const std::optional<std::string>& scenario_path,
                                             const std::vector<std::string>& sets, std::string* used_path) {
  std::string path;
  if (scenario_path) {
    path = *scenario_path;
  } else {
    const fs::path beside = fs::path(dump_path).parent_path() / "scenario.resolved.toml";
    if (!fs::exists(beside)) {
      if (!sets.empty()) bad_input("--set", "--set needs a scenario: give --scenario");
      return std::nullopt;
    }
    path = beside.string();
  }
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  if (used_path) *used_path = path;
  return prepare_run(read_scenario(path, overrides));
}

void parse_size(const std::string& text, const std::string& option, int& width_px, int& height_px) {
  const std::size_t x = text.find('x');
  auto whole = [&](const std::string& s, int& out) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = std::stoi(s);
    return out >= 16 && out <= 8192;
  };
  if (x == std::string::npos || !whole(text.substr(0, x), width_px) || !whole(text.substr(x + 1), height_px)) {
    bad_input(option, "expected WIDTHxHEIGHT in pixels, each 16 ... 8192, like 1600x1200 (got '" + text + "')");
  }
}

}  // namespace packsim::render
