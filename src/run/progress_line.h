// A one-line progress report on a terminal (stderr), rewritten in place at most four times a
// second; silent when stderr is not a terminal, so logs and CI output stay clean.
#pragma once

#include <chrono>

#include "run/run_driver.h"

namespace packsim {

class ProgressLine : public RunObserver {
 public:
  // Enabled when `wanted` and stderr is a terminal.
  explicit ProgressLine(bool wanted = true);
  void on_progress(const RunProgress& p) override;
  void finish();  // ends the line

 private:
  bool enabled_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace packsim
