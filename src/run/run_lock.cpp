#include "run/run_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "scenario/diagnostics.h"

namespace packsim {

namespace {

std::string lock_path(const std::string& dir) { return dir + "/.packsim.lock"; }

long pid_in(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::strtol(text, nullptr, 10) : 0;
}

[[noreturn]] void in_use(const std::string& dir, long pid) {
  Diagnostics d;
  d.error_sentence(SourceLoc{dir, 0, 0, ""}, "",
                   "'" + dir + "' is being written by another packsim run (process " + std::to_string(pid) +
                       "); wait for it to end, or stop it first");
  throw InputError{d};
}

}  // namespace

RunLock::RunLock(const std::string& dir) : path_(lock_path(dir)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot create " + path_ + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const long owner = pid_in(fd_);
    ::close(fd_);
    fd_ = -1;
    in_use(dir, owner);
  }
  const std::string pid = std::to_string(long(getpid())) + "\n";
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
    // The lock holds without the pid; only the message of a second writer would lack it.
  }
}

RunLock::~RunLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // before the unlock, so no other process locks a file about to vanish
  ::close(fd_);
}

long run_directory_writer(const std::string& dir) {
  const int fd = ::open(lock_path(dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  long owner = 0;
  if (flock(fd, LOCK_SH | LOCK_NB) != 0) owner = std::max(1L, pid_in(fd));
  else flock(fd, LOCK_UN);
  ::close(fd);
  return owner;
}

void refuse_if_being_written(const std::string& dir) {
  if (const long pid = run_directory_writer(dir)) in_use(dir, pid);
}

}  // namespace packsim
