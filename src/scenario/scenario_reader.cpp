// TOML -> ScenarioSpec. The schema (scenario_schema.h) is walked by TomlReader, which reads
// each declared key from the current table, records where it came from, and reports type
// problems and unknown keys. Every problem is collected before throwing, so the user sees
// all of them at once.
#include "scenario/scenario_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <type_traits>

#include <toml++/toml.h>

#include "scenario/number_format.h"
#include "scenario/scenario_schema.h"
#include "scenario/toml_overrides.h"

namespace packsim {
namespace {

// The scenario split into lines, for the caret under an error.
class SourceLines {
 public:
  explicit SourceLines(const std::string& text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(std::move(line));
      start = end + 1;
    }
  }
  std::string line(std::size_t n) const { return n >= 1 && n <= lines_.size() ? lines_[n - 1] : ""; }

 private:
  std::vector<std::string> lines_;
};

std::string join(const std::vector<std::string>& words, const char* sep = ", ") {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

// What a node holds, for "(got ...)": `string "five"`, `integer 5`, `array of 2 elements`.
std::string describe(const toml::node& n) {
  if (const auto* s = n.as_string()) return "string " + toml_string(s->get());
  if (const auto* i = n.as_integer()) return "integer " + std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return "float " + shortest_number(f->get());
  if (const auto* b = n.as_boolean()) return std::string("boolean ") + (b->get() ? "true" : "false");
  if (const auto* a = n.as_array()) {
    if (a->empty()) return "empty array";
    return "array of " + std::to_string(a->size()) + (a->size() == 1 ? " element" : " elements");
  }
  if (n.is_table()) return "table";
  std::ostringstream os;  // dates and times
  n.visit([&](const auto& v) {
    if constexpr (toml::is_date<decltype(v)>) os << "date " << v;
    else if constexpr (toml::is_time<decltype(v)>) os << "time " << v;
    else if constexpr (toml::is_date_time<decltype(v)>) os << "date-time " << v;
  });
  return os.str();
}

// The node's value when it is a finite number (an integer counts); else nullopt, and
// `problem` says what it holds instead (`string "a"`, `nan`).
std::optional<double> finite_number(const toml::node& n, std::string& problem) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) {
    if (std::isfinite(f->get())) return f->get();
    problem = shortest_number(f->get());
    return std::nullopt;
  }
  problem = describe(n);
  return std::nullopt;
}

// A visitor for scenario_schema.h that fills a ScenarioSpec from a toml::table.
class TomlReader {
 public:
  TomlReader(ScenarioSpec& spec, Diagnostics& diag, const SourceLines& lines,
             const OverrideSources& overrides, const toml::table& root)
      : spec_(spec), diag_(diag), lines_(lines), overrides_(overrides) {
    frames_.push_back(Frame{&root, "", {}});
  }

  // Reports the unknown top-level keys; call after visiting.
  void finish() { report_unknown_keys(frames_.front()); }

  void number(const char* name, double& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    if (auto x = read_number(dotted(name), *n)) field = *x;
  }

  void optional_number(const char* name, std::optional<double>& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    if (auto x = read_number(dotted(name), *n)) field = *x;
  }

  template <class Int>
  void integer(const char* name, Int& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    const std::string key = dotted(name);
    const auto* i = n->as_integer();
    if (!i) return type_error(key, *n, "an integer");
    const std::int64_t x = i->get();
    // Seeds and counts that do not fit the field's type cannot be represented at all, so
    // they are rejected here rather than in validate().
    if constexpr (std::is_unsigned_v<Int>) {
      if (x < 0) return error(*n, key, "must be an integer >= 0 (got " + std::to_string(x) + ")");
    } else {
      using limits = std::numeric_limits<Int>;
      if (x < limits::min() || x > limits::max())
        return error(*n, key,
                     "must be an integer between " + std::to_string(limits::min()) + " and " +
                         std::to_string(limits::max()) + " (got " + std::to_string(x) + ")");
    }
    field = static_cast<Int>(x);
  }

  void boolean(const char* name, bool& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    if (const auto* b = n->as_boolean()) field = b->get();
    else type_error(dotted(name), *n, "true or false");
  }

  void optional_boolean(const char* name, std::optional<bool>& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    if (const auto* b = n->as_boolean()) field = b->get();
    else type_error(dotted(name), *n, "true or false");
  }

  void string(const char* name, std::string& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    if (const auto* s = n->as_string()) field = s->get();
    else type_error(dotted(name), *n, "a string");
  }

  template <class E, std::size_t N>
  void choice(const char* name, E& field, const std::array<E, N>& values, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    std::vector<std::string> words;
    for (E v : values) words.push_back(to_string(v));
    const std::string expected = "must be one of " + join(words);
    const std::string key = dotted(name);
    const auto* s = n->as_string();
    if (!s) return error(*n, key, expected + " (got " + describe(*n) + ")");
    for (std::size_t i = 0; i < N; ++i) {
      if (words[i] == s->get()) {
        field = values[i];
        return;
      }
    }
    std::string message = expected + " (got " + toml_string(s->get()) + ")";
    const std::string near = closest_match(s->get(), words);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    error(*n, key, message);
  }

  void point(const char* name, std::array<double, 3>& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    const toml::node* bad = nullptr;
    std::string problem;
    if (auto p = read_point(*n, bad, problem)) field = *p;
    else error(*bad, dotted(name), "must be an array of 3 finite numbers [x, y, z] (" + problem + ")");
  }

  void points(const char* name, std::vector<std::array<double, 3>>& field, const schema::Key&) {
    const toml::node* n = lookup(name);
    if (!n) return;
    const std::string key = dotted(name);
    const std::string expected = "must be an array of [x, y, z] points";
    const auto* a = n->as_array();
    if (!a) return type_error(key, *n, "an array of [x, y, z] points");
    std::vector<std::array<double, 3>> out;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node* bad = nullptr;
      std::string problem;
      auto p = read_point(*a->get(i), bad, problem);
      if (!p) {
        return error(*bad, key,
                     expected + " (point " + std::to_string(i + 1) + ": " + problem + ")");
      }
      out.push_back(*p);
    }
    field = std::move(out);
  }

  template <class Fn>
  void section(const char* name, Fn&& fn) {
    const std::string key = dotted(name);
    const toml::node* n = lookup(name);
    const toml::table* table = n ? n->as_table() : nullptr;
    if (n && !table) type_error(key, *n, "a table");
    // Visit even when absent, so nested names are registered the same way every time.
    frames_.push_back(Frame{table, key + ".", {}});
    fn();
    report_unknown_keys(frames_.back());
    frames_.pop_back();
  }

  // [materials.NAME] tables: the file's order is lost, toml::table iterates sorted by
  // name, which is the documented type order.
  template <class Item, class Fn>
  void named_sections(const char* name, std::vector<Item>& list, Fn&& fn) {
    const std::string key = dotted(name);
    const toml::node* n = lookup(name);
    if (!n) return;  // keep the default list
    const toml::table* table = n->as_table();
    if (!table) return type_error(key, *n, "a table of [" + key + ".NAME] tables");
    list.clear();
    for (auto&& [item_name, item_node] : *table) {
      const std::string item_key = key + "." + std::string(item_name.str());
      record(item_key, item_node);
      const toml::table* item_table = item_node.as_table();
      if (!item_table) {
        type_error(item_key, item_node, "a table");
        continue;
      }
      Item item;
      item.name = std::string(item_name.str());
      frames_.push_back(Frame{item_table, item_key + ".", {}});
      fn(item);
      report_unknown_keys(frames_.back());
      frames_.pop_back();
      list.push_back(std::move(item));
    }
  }

 private:
  struct Frame {
    const toml::table* table;       // nullptr when the table is absent (or not a table)
    std::string prefix;             // "feed." for [feed]; "" at the top level
    std::vector<std::string> known;  // keys the schema declared here so far
  };

  std::string dotted(const char* name) const { return frames_.back().prefix + name; }

  // Declares `name` valid in the current table and returns its node (location recorded),
  // or nullptr when it is absent.
  const toml::node* lookup(const char* name) {
    Frame& f = frames_.back();
    f.known.push_back(name);
    const toml::node* n = f.table ? f.table->get(name) : nullptr;
    if (n) record(f.prefix + name, *n);
    return n;
  }

  void record(const std::string& key, const toml::node& n) { spec_.locations[key] = where(n); }

  SourceLoc where(const toml::node& n) const {
    if (const SourceLoc* o = overrides_.find(n)) return *o;
    return where(n.source());
  }

  SourceLoc where(const toml::source_region& r) const {
    if (r.begin.line == 0 || !r.path) return SourceLoc{spec_.source_file, 0, 0, ""};
    return SourceLoc{spec_.source_file, static_cast<int>(r.begin.line),
                     static_cast<int>(r.begin.column), lines_.line(r.begin.line)};
  }

  std::optional<double> read_number(const std::string& key, const toml::node& n) {
    std::string problem;
    if (auto x = finite_number(n, problem)) return x;
    if (n.is_floating_point()) error(n, key, "must be a finite number (got " + problem + ")");
    else type_error(key, n, "a number");
    return std::nullopt;
  }

  // An [x, y, z] of finite numbers; else `bad` and `problem` say what is wrong.
  static std::optional<std::array<double, 3>> read_point(const toml::node& n, const toml::node*& bad,
                                                         std::string& problem) {
    bad = &n;
    const auto* a = n.as_array();
    if (!a || a->size() != 3) {
      problem = "got " + describe(n);
      return std::nullopt;
    }
    std::array<double, 3> p{};
    for (std::size_t i = 0; i < 3; ++i) {
      std::string why;
      auto x = finite_number(*a->get(i), why);
      if (!x) {
        bad = a->get(i);
        problem = "element " + std::to_string(i + 1) + " is " + why;
        return std::nullopt;
      }
      p[i] = *x;
    }
    return p;
  }

  void error(const toml::node& n, const std::string& key, const std::string& message) {
    diag_.error(where(n), key, message);
  }
  void type_error(const std::string& key, const toml::node& n, const std::string& expected) {
    error(n, key, "must be " + expected + " (got " + describe(n) + ")");
  }

  void report_unknown_keys(const Frame& f) {
    if (!f.table) return;
    for (auto&& [k, node] : *f.table) {
      const std::string name(k.str());
      if (std::find(f.known.begin(), f.known.end(), name) != f.known.end()) continue;
      const std::string key = f.prefix + name;
      std::string message = "unknown key '" + key + "'";
      const std::string near = closest_match(name, f.known);
      if (!near.empty()) {
        message += "; did you mean '" + f.prefix + near + "'?";
      } else {
        const std::string here =
            f.prefix.empty() ? "at the top level" : "in [" + f.prefix.substr(0, f.prefix.size() - 1) + "]";
        message += "; valid keys " + here + " are " + join(f.known);
      }
      // Point at the key itself; a key made by --set points at the override.
      const SourceLoc* o = overrides_.find(node);
      diag_.error_sentence(o ? *o : k.source().begin.line ? where(k.source()) : where(node), key, message);
    }
  }

  ScenarioSpec& spec_;
  Diagnostics& diag_;
  const SourceLines& lines_;
  const OverrideSources& overrides_;
  std::vector<Frame> frames_;
};

InputError single_error(SourceLoc where, const std::string& sentence) {
  InputError e;
  e.diagnostics.error_sentence(std::move(where), "", sentence);
  return e;
}

}  // namespace

ScenarioSpec read_scenario_text(const std::string& text, const std::string& name,
                                const std::vector<Override>& overrides) {
  ScenarioSpec spec;
  spec.source_file = name;
  const SourceLines lines(text);

  // 1. Syntax. toml++ stops at the first syntax error, so there is at most one.
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(name));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw single_error(SourceLoc{name, static_cast<int>(b.line), static_cast<int>(b.column),
                                 lines.line(b.line)},
                       "TOML syntax error: " + std::string(e.description()));
  }

  // 2. Overrides edit the table, so everything below treats them like file contents.
  Diagnostics diag;
  OverrideSources sources;
  apply_overrides(root, overrides, sources, diag);

  // 3. Keys and types, all problems collected.
  TomlReader reader(spec, diag, lines, sources, root);
  schema::visit_scenario(reader, spec);
  reader.finish();
  if (!diag.empty()) {
    diag.sort_by_location();  // found in schema order; shown in file order
    throw InputError{diag};
  }
  return spec;
}

ScenarioSpec read_scenario(const std::string& path, const std::vector<Override>& overrides) {
  auto fail = [&](int err) {
    return single_error(SourceLoc{}, "cannot read scenario file '" + path + "': " + std::strerror(err));
  };
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw fail(errno);
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  const int err = errno;  // fread sets it (EISDIR for a folder)
  std::fclose(f);
  if (failed) throw fail(err ? err : EIO);
  return read_scenario_text(text, path, overrides);
}

}  // namespace packsim
