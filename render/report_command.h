// `packsim report RUN_DIR [-o report.html]`: one self-contained HTML page for a run, to mail
// to a colleague: the scenario as run, the summary and analysis numbers next to the paper's
// values where they apply, renders of the packing, the figures and the energy landscape.
// Images are embedded as base64 PNG; the page loads nothing (no scripts, fonts or links).
#pragma once

#include <optional>
#include <string>

namespace packsim::render {

struct ReportOptions {
  std::string run_dir;
  std::optional<std::string> out;  // default RUN_DIR/report.html
  bool force = false;
};

// Bad input (exit 2, nothing written): no run directory, an existing page without --force.
// Without gnuplot the page is written without the plots and says so.
int report_command(const ReportOptions& options);

}  // namespace packsim::render
