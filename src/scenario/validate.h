// Range and consistency checks on a ScenarioSpec that need no geometry: sizes > 0,
// counts >= 1, coefficients in range, options that go together. Every problem is added to
// `diag` with the SourceLoc of its key. Geometry-dependent checks (particle larger than the
// container, a batch that cannot fit the feed cross-section, mesh files) live in
// run/prepare_run.h, which builds the container.
#pragma once

#include "scenario/diagnostics.h"
#include "scenario/scenario_spec.h"

namespace packsim {

void validate(const ScenarioSpec& spec, Diagnostics& diag);

// The location recorded for `key`, or the scenario file with no line when none was recorded.
SourceLoc location_of(const ScenarioSpec& spec, const std::string& key);

}  // namespace packsim
