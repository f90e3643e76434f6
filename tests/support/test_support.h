// Helpers shared by the test binaries: temporary folders and running the packsim program.
#pragma once

#include <string>
#include <vector>

namespace packsim::test {

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct CommandResult {
  int exit_status = -1;
  std::string output;  // stdout and stderr together
};

// Runs the built packsim binary with `args` (a shell-quoted string), capturing its output.
CommandResult run_packsim(const std::string& args);

std::string read_text(const std::string& path);
void write_text(const std::string& path, const std::string& text);
bool file_exists(const std::string& path);

// The lines of a CSV text split at commas (no quoting), header first.
std::vector<std::vector<std::string>> csv_rows(const std::string& text);

}  // namespace packsim::test
