#include "run/campaign.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "run/prepare_run.h"
#include "scenario/diagnostics.h"

namespace packsim {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const SourceLoc& where, const std::string& key, const std::string& sentence) {
  Diagnostics d;
  d.error_sentence(where, key, sentence);
  throw InputError{d};
}

class CampaignFile {
 public:
  explicit CampaignFile(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) bad(SourceLoc{path_, 0, 0, ""}, "", "cannot read the campaign file '" + path_ + "'");
    std::ostringstream text;
    text << in.rdbuf();
    std::string line;
    std::istringstream split(text.str());
    while (std::getline(split, line)) lines_.push_back(line);
    try {
      root_ = toml::parse(text.str(), path_);
    } catch (const toml::parse_error& e) {
      bad(at(e.source()), "", "TOML syntax error: " + std::string(e.description()));
    }
  }
  const toml::table& root() const { return root_; }
  SourceLoc at(const toml::source_region& r) const {
    const int line = int(r.begin.line);
    return SourceLoc{path_, line, int(r.begin.column), line >= 1 && line <= int(lines_.size()) ? lines_[size_t(line - 1)] : ""};
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::string> lines_;
  toml::table root_;
};

// A TOML value as the text of a --set override.
std::string toml_text(const toml::node& n) {
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_floating_point()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v->get());
    return buf;
  }
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = n.as_string()) {
    std::string out = "\"";
    for (char c : v->get()) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + toml_text(*a->get(i));
    return out + "]";
  }
  return "";
}

// Dotted keys from a table, quoted ("feed.batch" = ...) or nested ([vary.feed] batch = ...).
void flatten(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key + ".", out);
    } else {
      out.emplace_back(key, &v);
    }
  }
}

// Most points a campaign may have: a grid past this is a typo (seeds = 1e9), not a study.
constexpr std::size_t kMaxCampaignPoints = 100000;

// A seed as written in a campaign, a --vary list or a --set: a non-negative integer.
std::uint64_t seed_value(const std::string& text, const SourceLoc& where, const std::string& key) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || v < 0) bad(where, key, key + ": expected a non-negative integer seed (got " + text + ")");
  return std::uint64_t(v);
}

// Where each point's seed comes from: the seeds list (`seeds`, --seeds), or a varied `seed`
// ([vary] seed, --vary seed=), or a fixed one ([set] seed, --set seed=), else the scenario's
// own. Naming it in two of these places is refused, so the seed a table records is the seed
// its run used. Then every point is made: the vary keys' combinations, seeds fastest.
void finish(Campaign& c, std::vector<std::vector<std::string>> values, std::vector<std::uint64_t> seeds,
            const SourceLoc& seeds_where) {
  const SourceLoc where = seeds.empty() ? SourceLoc{c.scenario_path, 0, 0, ""} : seeds_where;
  for (size_t k = 0; k < c.vary_keys.size(); ++k) {
    if (c.vary_keys[k] != "seed") continue;
    if (!seeds.empty()) bad(where, "seed", "seeds are given twice: as a seeds list and as a varied seed; give one");
    for (const std::string& v : values[k]) seeds.push_back(seed_value(v, SourceLoc{"vary", 0, 0, ""}, "vary.seed"));
    c.vary_keys.erase(c.vary_keys.begin() + std::ptrdiff_t(k));
    values.erase(values.begin() + std::ptrdiff_t(k));
    break;
  }
  for (size_t k = 0; k < c.fixed.size(); ++k) {
    if (c.fixed[k].key != "seed") continue;
    if (!seeds.empty()) {
      bad(SourceLoc{"--set", 0, 0, "seed=" + c.fixed[k].value}, "seed",
          "seed is set for every point (" + c.fixed[k].value + ") and also given as seeds or a varied seed; give one");
    }
    seeds.push_back(seed_value(c.fixed[k].value, SourceLoc{"--set", 0, 0, "seed=" + c.fixed[k].value}, "seed"));
    c.fixed.erase(c.fixed.begin() + std::ptrdiff_t(k));
    break;
  }
  // The scenario's own seed (reading it also checks the scenario exists and parses).
  if (seeds.empty()) seeds.push_back(read_scenario(c.scenario_path, c.fixed).seed);

  size_t total = seeds.size();
  for (const auto& v : values) {
    total *= v.size();
    if (total > kMaxCampaignPoints) break;
  }
  if (total > kMaxCampaignPoints) {
    bad(where, "seeds", "the campaign would have more than " + std::to_string(kMaxCampaignPoints) +
                            " points (seeds times every combination of the varied values); split it");
  }
  for (size_t i = 0; i < total; ++i) {
    CampaignPoint p;
    p.index = int(i);
    size_t rest = i;
    p.seed = seeds[rest % seeds.size()];
    rest /= seeds.size();
    std::vector<Override> varied(values.size());
    for (size_t k = values.size(); k-- > 0;) {
      varied[k] = Override{c.vary_keys[k], values[k][rest % values[k].size()]};
      rest /= values[k].size();
    }
    p.varied = varied;
    char name[16];
    std::snprintf(name, sizeof name, "%04zu", i);
    p.dir = (fs::path(c.out_dir) / "points" / name).string();
    c.points.push_back(p);
  }
}

}  // namespace

std::vector<Override> Campaign::overrides(const CampaignPoint& p) const {
  std::vector<Override> all = fixed;
  all.insert(all.end(), p.varied.begin(), p.varied.end());
  all.push_back(Override{"seed", std::to_string(p.seed)});
  return all;
}

Campaign read_campaign(const std::string& path, const std::vector<Override>& extra_sets) {
  const CampaignFile file(path);
  const toml::table& root = file.root();
  Campaign c;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key != "scenario" && key != "out" && key != "seeds" && key != "vary" && key != "set") {
      bad(file.at(k.source()), key, "unknown campaign key '" + key + "'; expected scenario, out, seeds, [vary] or [set]");
    }
  }
  const auto* scenario = root.get_as<std::string>("scenario");
  if (!scenario) bad(SourceLoc{path, 0, 0, ""}, "scenario", "expected scenario = \"FILE.toml\" (the scenario to vary)");
  const fs::path base = fs::path(path).parent_path();
  c.scenario_path = fs::path(scenario->get()).is_absolute() ? scenario->get() : (base / scenario->get()).string();
  if (const auto* out = root.get_as<std::string>("out")) {
    c.out_dir = out->get();
  } else {
    c.out_dir = (fs::path("runs") / fs::path(path).stem()).string();
  }

  std::vector<std::uint64_t> seeds;
  if (const toml::node* s = root.get("seeds")) {
    if (const auto* k = s->as_integer()) {
      if (k->get() < 1 || std::size_t(k->get()) > kMaxCampaignPoints) {
        bad(file.at(s->source()), "seeds", "expected a count 1 ... " + std::to_string(kMaxCampaignPoints) +
                                               " or a list of seeds (got " + toml_text(*s) + ")");
      }
      for (std::int64_t i = 1; i <= k->get(); ++i) seeds.push_back(std::uint64_t(i));
    } else if (const auto* a = s->as_array()) {
      for (const toml::node& e : *a) {
        const auto* seed = e.as_integer();
        if (!seed || seed->get() < 0) bad(file.at(e.source()), "seeds", "expected non-negative integer seeds (got " + toml_text(e) + ")");
        seeds.push_back(std::uint64_t(seed->get()));
      }
    } else {
      bad(file.at(s->source()), "seeds", "expected a count or a list of integers (got " + toml_text(*s) + ")");
    }
    if (seeds.empty()) bad(file.at(s->source()), "seeds", "expected at least one seed (got an empty list)");
  }

  std::vector<std::vector<std::string>> values;
  if (const toml::node* vary = root.get("vary")) {
    const auto* t = vary->as_table();
    if (!t) bad(file.at(vary->source()), "vary", "expected a table [vary] of KEY = [values]");
    std::vector<std::pair<std::string, const toml::node*>> keys;
    flatten(*t, "", keys);
    for (const auto& [key, node] : keys) {
      const auto* a = node->as_array();
      if (!a || a->empty()) bad(file.at(node->source()), "vary." + key, "expected a non-empty list of values (got " + toml_text(*node) + ")");
      c.vary_keys.push_back(key);
      values.emplace_back();
      for (const toml::node& e : *a) values.back().push_back(toml_text(e));
    }
  }
  if (const toml::node* set = root.get("set")) {
    const auto* t = set->as_table();
    if (!t) bad(file.at(set->source()), "set", "expected a table [set] of KEY = value");
    std::vector<std::pair<std::string, const toml::node*>> keys;
    flatten(*t, "", keys);
    for (const auto& [key, node] : keys) c.fixed.push_back(Override{key, toml_text(*node)});
  }
  c.fixed.insert(c.fixed.end(), extra_sets.begin(), extra_sets.end());
  const toml::node* seeds_node = root.get("seeds");
  finish(c, std::move(values), std::move(seeds), seeds_node ? file.at(seeds_node->source()) : SourceLoc{path, 0, 0, ""});
  return c;
}

Campaign campaign_from_arguments(const std::string& scenario_path, const std::vector<std::string>& vary, int seeds,
                                 const std::string& out_dir, const std::vector<Override>& extra_sets) {
  Campaign c;
  c.scenario_path = scenario_path;
  c.out_dir = out_dir.empty() ? (fs::path("runs") / (fs::path(scenario_path).stem().string() + "-sweep")).string() : out_dir;
  std::vector<std::vector<std::string>> values;
  for (const std::string& item : vary) {
    const Override o = parse_override(item);
    std::vector<std::string> list;
    std::string value;
    std::istringstream in(o.value);
    while (std::getline(in, value, ',')) list.push_back(value);
    if (list.empty()) bad(SourceLoc{"--vary", 0, 0, item}, o.key, "expected --vary KEY=v1,v2,... (got no values)");
    c.vary_keys.push_back(o.key);
    values.push_back(list);
  }
  if (seeds < 0 || std::size_t(seeds) > kMaxCampaignPoints) {
    bad(SourceLoc{"--seeds", 0, 0, ""}, "--seeds",
        "--seeds: expected 1 ... " + std::to_string(kMaxCampaignPoints) + " (got " + std::to_string(seeds) + ")");
  }
  std::vector<std::uint64_t> seed_list;
  for (int i = 1; i <= seeds; ++i) seed_list.push_back(std::uint64_t(i));
  c.fixed = extra_sets;
  finish(c, std::move(values), std::move(seed_list), SourceLoc{"--seeds", 0, 0, ""});
  return c;
}

void check_campaign(const Campaign& c) {
  for (const CampaignPoint& p : c.points) {
    try {
      prepare_run(read_scenario(c.scenario_path, c.overrides(p)));
    } catch (InputError& e) {
      std::string what = "campaign point " + std::to_string(p.index) + " (";
      for (const Override& o : p.varied) what += o.key + "=" + o.value + ", ";
      what += "seed=" + std::to_string(p.seed) + ") cannot run";
      e.diagnostics.error_sentence(SourceLoc{c.scenario_path, 0, 0, ""}, "", what);
      throw;
    }
  }
}

}  // namespace packsim
