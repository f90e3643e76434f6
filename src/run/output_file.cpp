#include "run/output_file.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>

#include "scenario/diagnostics.h"

namespace packsim {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad_input(const std::string& where, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(SourceLoc{where, 0, 0, ""}, "", sentence);
  throw InputError{d};
}

}  // namespace

bool folder_is_writable(const std::string& folder) {
  std::string probe = (fs::path(folder) / ".packsim-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

void check_output_file(const std::string& path, bool force, const std::string& option, const std::string& extension) {
  if (path.empty()) bad_input(option, "expected an output file name (got an empty one)");
  if (fs::is_directory(path)) bad_input(option, "'" + path + "' is a directory; expected a file name");
  if (!extension.empty() &&
      (path.size() <= extension.size() || path.compare(path.size() - extension.size(), extension.size(), extension) != 0)) {
    bad_input(option, "expected a file name ending in " + extension + " (got '" + path + "')");
  }
  if (fs::exists(path) && !force) bad_input(option, "'" + path + "' exists; use --force to replace it");
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  if (!fs::is_directory(folder)) bad_input(option, "cannot write '" + path + "': folder '" + folder.string() + "' does not exist");
  if (!folder_is_writable(folder.string())) {
    bad_input(option, "cannot write '" + path + "': folder '" + folder.string() + "' is not writable");
  }
}

}  // namespace packsim
