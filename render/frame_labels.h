// The analysis labels a colouring needs, computed when the dump does not carry them: a dump
// written by another program (or by packsim.write_dump) has no `structure` column, yet
// `--color-by structure` is well defined once the container is known.
#pragma once

#include "io/lammps_dump.h"
#include "render/colors.h"
#include "run/prepare_run.h"

namespace packsim::render {

// Adds the columns of `packsim analyze --dump` (structure, interior, node_distance_d, ...) to
// `frame` when `choice` colours by structure and the frame has no `structure` column; the
// frame's own columns are kept. Returns true when it computed them.
bool add_missing_labels(DumpFrame& frame, const ColorChoice& choice, const PreparedRun& run);

}  // namespace packsim::render
