// RunLock: one process at a time writes a run directory. A run holds an flock on
// RUN_DIR/.packsim.lock while it writes; the kernel drops it when the process ends, however
// it ends (even SIGKILL), so a lock never outlives its run. The file holds the owner's pid,
// for the message a second writer gets.
#pragma once

#include <string>

namespace packsim {

class RunLock {
 public:
  // Takes the lock; throws InputError naming the pid when another process holds it.
  explicit RunLock(const std::string& dir);
  ~RunLock();  // releases the lock and removes the file
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// The pid of the process writing `dir` now, or 0 when none is.
long run_directory_writer(const std::string& dir);

// Throws InputError naming the pid when another process is writing `dir`.
void refuse_if_being_written(const std::string& dir);

}  // namespace packsim
