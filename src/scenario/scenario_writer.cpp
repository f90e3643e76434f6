// ScenarioSpec -> TOML. TomlWriter walks the schema (scenario_schema.h) and prints each key
// that this spec uses, with its unit as a comment. Numbers print in their shortest exact
// form, so reading the output back gives the same spec.
#include "scenario/scenario_writer.h"

#include <vector>

#include "scenario/implicit_rules.h"
#include "scenario/number_format.h"
#include "scenario/scenario_schema.h"

namespace packsim {
namespace {

class TomlWriter {
 public:
  TomlWriter() { frames_.push_back(Frame{}); }

  // The finished document: top-level keys, then the tables in schema order.
  std::string text() const { return frames_.front().body + frames_.front().tables; }

  void number(const char* key, double x, const schema::Key& k) {
    if (k.used) line(key, toml_float(x), k);
  }

  // Unset optional keys: write the value they resolve to when the schema knows it,
  // else a comment saying what happens at run time.
  void optional_number(const char* key, const std::optional<double>& x, const schema::Key& k) {
    if (!k.used) return;
    if (x) return line(key, toml_float(*x), k);
    if (k.unset_value) return line(key, toml_float(*k.unset_value), k, k.unset_note);
    frames_.back().body += "# " + std::string(key) + " not set: " + k.unset_note + "\n";
  }

  template <class Int>
  void integer(const char* key, Int x, const schema::Key& k) {
    if (k.used) line(key, std::to_string(x), k);
  }

  void boolean(const char* key, bool x, const schema::Key& k) {
    if (k.used) line(key, x ? "true" : "false", k);
  }

  void optional_boolean(const char* key, const std::optional<bool>& x, const schema::Key& k) {
    if (!k.used) return;
    if (x) return boolean(key, *x, k);
    frames_.back().body += "# " + std::string(key) + " not set: " + k.unset_note + "\n";
  }

  void string(const char* key, const std::string& s, const schema::Key& k) {
    if (k.used) line(key, toml_string(s), k);
  }

  template <class E, std::size_t N>
  void choice(const char* key, E x, const std::array<E, N>&, const schema::Key& k) {
    if (k.used) line(key, toml_string(to_string(x)), k);
  }

  void point(const char* key, const std::array<double, 3>& p, const schema::Key& k) {
    if (k.used) line(key, point_text(p), k);
  }

  // One point per line: hulls can have many vertices.
  void points(const char* key, const std::vector<std::array<double, 3>>& ps, const schema::Key& k) {
    if (!k.used) return;
    std::string value = "[";
    for (const auto& p : ps) value += "\n  " + point_text(p) + ",";
    value += ps.empty() ? "]" : "\n]";
    line(key, value, k);
  }

  template <class Fn>
  void section(const char* name, Fn&& fn) {
    open(toml_key(name));
    fn();
    close();
  }

  template <class Item, class Fn>
  void named_sections(const char* name, const std::vector<Item>& items, Fn&& fn) {
    // An empty list still writes the (empty) table, so it reads back as empty rather than
    // as the default material.
    if (items.empty()) {
      open(toml_key(name));
      close();
    }
    for (const Item& item : items) {
      open(toml_key(name) + "." + toml_key(item.name));
      fn(item);
      close();
    }
  }

 private:
  struct Frame {
    std::string header;  // dotted TOML table name, "" at the top level
    std::string body;    // key = value lines
    std::string tables;  // nested tables, already rendered
  };

  static std::string point_text(const std::array<double, 3>& p) {
    return "[" + toml_float(p[0]) + ", " + toml_float(p[1]) + ", " + toml_float(p[2]) + "]";
  }

  void line(const char* key, const std::string& value, const schema::Key& k, const char* note = "") {
    std::string comment = k.unit;
    if (*note) comment += std::string(comment.empty() ? "" : "; ") + "default: " + note;
    frames_.back().body += toml_key(key) + " = " + value + (comment.empty() ? "" : "  # " + comment) + "\n";
  }

  void open(const std::string& name) {
    const std::string& parent = frames_.back().header;
    frames_.push_back(Frame{parent.empty() ? name : parent + "." + name, "", ""});
  }

  // Keys of a table must come before its sub-tables, so a table is rendered only once
  // complete.
  void close() {
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    frames_.back().tables += "\n[" + f.header + "]\n" + f.body + f.tables;
  }

  std::vector<Frame> frames_;
};

}  // namespace

std::string write_resolved_toml(const ScenarioSpec& spec) {
  TomlWriter writer;
  schema::visit_scenario(writer, spec);
  std::string head = "# Resolved packsim scenario";
  if (!spec.source_file.empty()) head += " from " + spec.source_file;
  head +=
      ".\n# Every value the run uses, defaults included; units and meanings in "
      "scenarios/README.md.\n";
  for (const std::string& rule : implicit_rules(spec)) head += "# rule: " + rule + "\n";
  if (spec.container.kind == ContainerKind::Mesh)
    head += "# container.file is relative to the folder of the scenario it was read from.\n";
  return head + "\n" + writer.text();
}

}  // namespace packsim
