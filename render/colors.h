// Particle colours. Structure classes follow the paper (FCC green, other white) and OVITO's
// a-CNA defaults for the rest, so a render and an OVITO session of the same dump agree:
//   other (0) 0.95 0.95 0.95 white   fcc (1) 0.40 1.00 0.40 green
//   hcp   (2) 1.00 0.40 0.40 red     bcc (3) 0.40 0.40 1.00 blue    ico (4) 0.95 0.80 0.20 gold
// (OVITO 3, "Adaptive common neighbor analysis", default structure colours.)
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/lammps_dump.h"
#include "render/image.h"

namespace packsim::render {

enum class ColorBy {
  Auto,       // structure when the dump has the column, else type when there are several, else none
  Structure,  // dump column `structure` (0..4)
  Type,       // material type, a qualitative palette
  Height,     // centre z, viridis from the lowest to the highest centre
  None,       // one neutral colour: light grey spheres, ivory dice
  Column,     // any other dump column, viridis from its minimum to its maximum
};

struct ColorChoice {
  ColorBy by = ColorBy::Auto;
  std::string column;  // ColorBy::Column
};

// "auto", "structure", "type", "height", "none", or the name of a dump column.
ColorChoice parse_color_by(const std::string& text);

Rgb structure_color(int structure);  // the table above; out-of-range values are "other"
Rgb type_color(int type);            // Okabe-Ito palette (colour-blind safe), cycling from type 1
Rgb viridis(double t);               // t in 0..1 (clamped), matplotlib's viridis, 9 knots
inline constexpr Rgb kNeutralColor{0.82f, 0.82f, 0.84f};
inline constexpr Rgb kIvoryColor{0.96f, 0.94f, 0.88f};  // dice, as real ones

struct ParticleColors {
  std::vector<Rgb> rgb;  // one per particle of the frame
  std::string legend;    // what the colours mean, for the command's output line
};

// Throws std::invalid_argument naming the missing column and the columns there are.
// `drawn` (one flag per particle; empty = all) limits the legend's counts to the particles
// actually drawn, e.g. those a clip plane keeps; every particle still gets a colour.
ParticleColors particle_colors(const DumpFrame& frame, const ColorChoice& choice, const std::vector<bool>& drawn = {});

}  // namespace packsim::render
