// known_scenario_keys() and unit_of_key(): the schema walked by a visitor that only
// records names and units.
#include <stdexcept>
#include <utility>
#include <vector>

#include "scenario/scenario_reader.h"
#include "scenario/scenario_schema.h"

namespace packsim {
namespace {

struct KeyEntry {
  std::string key;
  std::string unit;
};

class KeyLister {
 public:
  std::vector<KeyEntry> keys;

  template <class T>
  void number(const char* key, const T&, const schema::Key& k) { add(key, k); }
  template <class T>
  void optional_number(const char* key, const T&, const schema::Key& k) { add(key, k); }
  template <class T>
  void integer(const char* key, const T&, const schema::Key& k) { add(key, k); }
  void boolean(const char* key, const bool&, const schema::Key& k) { add(key, k); }
  void optional_boolean(const char* key, const std::optional<bool>&, const schema::Key& k) { add(key, k); }
  void string(const char* key, const std::string&, const schema::Key& k) { add(key, k); }
  template <class E, class Values>
  void choice(const char* key, const E&, const Values&, const schema::Key& k) { add(key, k); }
  template <class T>
  void point(const char* key, const T&, const schema::Key& k) { add(key, k); }
  template <class T>
  void points(const char* key, const T&, const schema::Key& k) { add(key, k); }

  template <class Fn>
  void section(const char* name, Fn&& fn) {
    const std::string saved = prefix_;
    prefix_ += std::string(name) + ".";
    fn();
    prefix_ = saved;
  }

  template <class Item, class Fn>
  void named_sections(const char* name, const std::vector<Item>&, Fn&& fn) {
    const std::string saved = prefix_;
    prefix_ += std::string(name) + ".<name>.";
    Item placeholder;
    fn(placeholder);
    prefix_ = saved;
  }

 private:
  void add(const char* key, const schema::Key& k) { keys.push_back({prefix_ + key, k.unit}); }
  std::string prefix_;
};

const std::vector<KeyEntry>& key_entries() {
  static const std::vector<KeyEntry> entries = [] {
    KeyLister lister;
    const ScenarioSpec spec;
    schema::visit_scenario(lister, spec);
    return std::move(lister.keys);
  }();
  return entries;
}

}  // namespace

std::vector<std::string> known_scenario_keys() {
  std::vector<std::string> out;
  for (const KeyEntry& e : key_entries()) out.push_back(e.key);
  return out;
}

std::string schema::unit_of_key(const std::string& dotted) {
  std::string key = dotted;
  // materials.NAME.KEY: NAME may itself hold dots (a quoted TOML key), so cut at both ends.
  const std::string materials = "materials.";
  if (key.compare(0, materials.size(), materials) == 0) {
    const std::size_t last = key.rfind('.');
    if (last > materials.size()) key = materials + "<name>" + key.substr(last);
  }
  for (const KeyEntry& e : key_entries())
    if (e.key == key) return e.unit;
  throw std::logic_error("unit_of_key: no scenario key '" + dotted + "'");
}

}  // namespace packsim
