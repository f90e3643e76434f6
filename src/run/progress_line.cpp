#include "run/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace packsim {

ProgressLine::ProgressLine(bool wanted)
    : enabled_(wanted && isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()), last_(start_) {}

void ProgressLine::on_progress(const RunProgress& p) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (printed_ && now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  printed_ = true;
  const double wall = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r  t %8.2f / %.0f s | fed %d/%d | awake %d | steps %lld | skipped %.1f s | wall %.1f s   ",
               p.t_s, p.t_end_s, p.fed, p.total, p.awake, static_cast<long long>(p.steps), p.skipped_s, wall);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_ && printed_) std::fprintf(stderr, "\n");
}

}  // namespace packsim
