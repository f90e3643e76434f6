#include "render/frame_labels.h"

#include "analysis/packing_analysis.h"

namespace packsim::render {

bool add_missing_labels(DumpFrame& frame, const ColorChoice& choice, const PreparedRun& run) {
  if (choice.by != ColorBy::Structure || frame.extra.count("structure") || frame.snapshot.particles.empty()) return false;
  const PackingAnalysis analysis = analyze_packing(frame.snapshot, run.spec, run.container);
  for (const ExtraColumn& c : analysis_columns(analysis)) frame.extra.emplace(c.name, c.values);
  return true;
}

}  // namespace packsim::render
