#include "scenario/toml_overrides.h"

#include <optional>

#include "scenario/number_format.h"

namespace packsim {
namespace {

std::string trim(const std::string& s) {
  const char* space = " \t\r\n";
  const std::size_t b = s.find_first_not_of(space);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(space) - b + 1);
}

// "a.b.c" -> {a, b, c}, with TOML's quoted parts: materials."glass beads".density ->
// {materials, glass beads, density} (a dot inside quotes is part of the name). nullopt when a
// part is empty ("a..b", ".a", "a.") or a quote is not closed.
std::optional<std::vector<std::string>> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  bool quoted_part = false;
  for (std::size_t i = 0; i <= key.size(); ++i) {
    if (i == key.size() || key[i] == '.') {
      const std::string name = quoted_part ? part : trim(part);
      if (name.empty() && !quoted_part) return std::nullopt;
      parts.push_back(name);
      part.clear();
      quoted_part = false;
      continue;
    }
    if ((key[i] == '"' || key[i] == '\'') && trim(part).empty()) {
      const std::size_t close = key.find(key[i], i + 1);
      if (close == std::string::npos) return std::nullopt;
      part = key.substr(i + 1, close - i - 1);
      quoted_part = true;
      i = close;
      // Only spaces may follow a quoted part before the next dot.
      while (i + 1 < key.size() && key[i + 1] == ' ') ++i;
      if (i + 1 < key.size() && key[i + 1] != '.') return std::nullopt;
      continue;
    }
    if (quoted_part) return std::nullopt;
    part += key[i];
  }
  return parts;
}

// VALUE parsed as the TOML document `v = VALUE`; nullopt unless that is exactly one key.
std::optional<toml::table> parse_value_document(const std::string& value) {
  try {
    const std::string text = "v = " + value + "\n";
    toml::table doc = toml::parse(std::string_view(text), std::string_view("--set"));
    if (doc.size() != 1 || !doc.contains("v")) return std::nullopt;
    return doc;
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

}  // namespace

void OverrideSources::add_path(std::shared_ptr<const std::string> path, SourceLoc where) {
  paths_.emplace_back(std::move(path), std::move(where));
}

void OverrideSources::add_table(const toml::node* table, SourceLoc where) {
  tables_.emplace_back(table, std::move(where));
}

const SourceLoc* OverrideSources::find(const toml::node& n) const {
  if (const auto& path = n.source().path) {
    for (const auto& [p, where] : paths_)
      if (p.get() == path.get()) return &where;
    return nullptr;  // a file node
  }
  // Only created tables lack a source. Newest first: a later override may have replaced
  // an earlier table, and its new table can reuse the address.
  for (auto it = tables_.rbegin(); it != tables_.rend(); ++it)
    if (it->first == &n) return &it->second;
  return nullptr;
}

SourceLoc override_loc(const Override& o) { return SourceLoc{"--set", 0, 0, o.key + "=" + o.value}; }

Override parse_override(const std::string& arg) {
  const std::size_t eq = arg.find('=');
  const std::string key = eq == std::string::npos ? "" : trim(arg.substr(0, eq));
  if (eq == std::string::npos || key.empty()) {
    InputError e;
    e.diagnostics.error_sentence(SourceLoc{"--set", 0, 0, arg}, "",
                                 "--set expects KEY=VALUE, e.g. --set feed.batch=5 (got '" + arg + "')");
    throw e;
  }
  return Override{key, arg.substr(eq + 1)};
}

void apply_overrides(toml::table& root, const std::vector<Override>& overrides,
                     OverrideSources& sources, Diagnostics& diag) {
  for (const Override& o : overrides) {
    const SourceLoc where = override_loc(o);
    const auto parts = split_key(o.key);
    if (!parts) {
      diag.error_sentence(where, o.key,
                          "--set key '" + o.key + "' is not a dotted key such as feed.batch");
      continue;
    }

    // A value that is not TOML is a bare word: the same text as a TOML string.
    std::optional<toml::table> doc = parse_value_document(o.value);
    if (!doc) doc = parse_value_document(toml_string(trim(o.value)));
    if (!doc) {  // only invalid UTF-8 gets here
      diag.error_sentence(where, o.key, "--set value for " + o.key + " is not valid UTF-8 text");
      continue;
    }
    toml::node& value = *doc->get("v");
    sources.add_path(value.source().path, where);

    // Walk to the parent table, creating missing tables like a [a.b] header would.
    toml::table* parent = &root;
    std::string walked;
    bool ok = true;
    for (std::size_t i = 0; i + 1 < parts->size(); ++i) {
      const std::string& part = (*parts)[i];
      walked += (walked.empty() ? "" : ".") + part;
      toml::node* next = parent->get(part);
      if (!next) {
        parent->insert(part, toml::table{});
        next = parent->get(part);
        sources.add_table(next, where);
      }
      if (!next->is_table()) {
        diag.error_sentence(where, o.key,
                            "cannot set " + o.key + ": " + walked + " is " + type_name(*next) +
                                ", not a table");
        ok = false;
        break;
      }
      parent = next->as_table();
    }
    if (!ok) continue;

    // Move (not copy) the node: toml++ drops the source region on copies, and the source is
    // how the reader tells this value came from --set.
    const std::string& last = parts->back();
    value.visit([&](auto&& concrete) { parent->insert_or_assign(last, std::move(concrete)); });
  }
}

}  // namespace packsim
