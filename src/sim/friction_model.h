// How contact friction is built (shared by the scenario and the engine layers).
#pragma once

namespace packsim {

// Sliding: Bullet's default, one friction row per contact point, along the current slip.
//   Coulomb friction opposes the slip exactly, but a resting contact resists slip in that
//   one direction only and can creep across it: a tower of cubes walks off and falls.
// Anchored: two fixed rows per contact point, chosen when the contact is made and kept
//   (Bullet's two friction directions with direction caching). A resting contact holds in
//   every direction; a sliding one sees the friction clamped per row, so up to sqrt(2) mu N
//   when sliding diagonally to the rows (docs/accuracy.md measures both).
enum class FrictionModel { Sliding, Anchored };

inline const char* to_string(FrictionModel f) { return f == FrictionModel::Sliding ? "sliding" : "anchored"; }

}  // namespace packsim
