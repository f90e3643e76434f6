// Campaign: a grid of runs of one scenario (packsim sweep). A campaign file
//
//   scenario = "hsp-spheres.toml"   # relative to the campaign file
//   out = "runs/nb-study"           # optional: default runs/<campaign file name>
//   seeds = [1, 2, 3]               # or an integer K for seeds 1..K; default: the scenario's
//   [vary]                          # every combination of these values (dotted keys, quoted
//   "feed.batch" = [1, 5, 20]       #   or as nested tables), first key slowest
//   [set]                           # the same for every point
//   "particles.count" = 300
//
// or the same from the command line (scenario, --vary KEY=v1,v2, --seeds K). Point i is the
// i-th combination, seeds fastest; its run directory is OUT/points/NNNN (zero-padded), so a
// point keeps its directory however the grid is printed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario_reader.h"

namespace packsim {

struct CampaignPoint {
  int index = 0;
  std::vector<Override> varied;  // this point's values of the campaign's vary keys, in key order
  std::uint64_t seed = 1;
  std::string dir;  // run directory
};

struct Campaign {
  std::string scenario_path;          // as given (absolute or relative to the working folder)
  std::string out_dir;
  std::vector<std::string> vary_keys;
  std::vector<Override> fixed;        // [set]
  std::vector<CampaignPoint> points;
  // The overrides of point i for packsim run: fixed, varied, seed.
  std::vector<Override> overrides(const CampaignPoint& p) const;
};

// Reads a campaign file; throws InputError (file:line:column, key, expected and found).
// `extra_sets` (the command line's --set) are applied after the file's [set].
//
// A point's seed comes from exactly one place: the seeds list (`seeds`, --seeds K), a varied
// `seed` ([vary] seed = [...], --vary seed=1,2), or a fixed one ([set] seed = 7, --set seed=7);
// without any, the scenario's own. Two of these at once is bad input. The seed a point records
// (and table.csv shows) is the one its run is given.
Campaign read_campaign(const std::string& path, const std::vector<Override>& extra_sets = {});

// The command-line form: `vary` items are "KEY=v1,v2,..." (TOML values; a value holding a
// comma, like an array, needs the campaign file). seeds <= 0: no seeds list.
Campaign campaign_from_arguments(const std::string& scenario_path, const std::vector<std::string>& vary, int seeds,
                                 const std::string& out_dir, const std::vector<Override>& extra_sets = {});

// Every point's scenario read and prepared, as packsim run would (bad input throws, naming
// the point), so a campaign fails before it starts rather than at point 37.
void check_campaign(const Campaign& c);

}  // namespace packsim
