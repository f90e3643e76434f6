// prepare_run: everything between a parsed scenario and a run that cannot fail on its
// input. Validates the spec, builds the container, checks what needs geometry (a particle
// larger than the container, a batch that cannot fit the feed cross-section), and fills in
// every default that depends on the particle size or the container, so the resolved
// scenario written next to the results holds the values actually used.
#pragma once

#include "geometry/container.h"
#include "scenario/scenario_spec.h"

namespace packsim {

struct PreparedRun {
  ScenarioSpec spec;  // validated, with every optional default resolved
  Container container;
};

// Throws InputError (all problems, with locations) when the scenario cannot run.
PreparedRun prepare_run(ScenarioSpec spec);

// Fraction of a feed cross-section that randomly placed disks can cover before placement
// gets hard: random sequential addition of disks jams at 0.547 (Hinrichsen et al., J. Stat.
// Phys. 44, 793 (1986)); a batch needing more is rejected rather than left to chance.
constexpr double kMaxFeedCoverage = 0.5;

}  // namespace packsim
