#ifndef MPTEB_FRAMEWORK_OPTIONS_H_
#define MPTEB_FRAMEWORK_OPTIONS_H_

// A config struct's options as one table: each option's YAML key, the field
// it sets, its unit, allowed range and one line of help.  The same table
// reads a YAML map into the struct (unknown keys, ranges and renamed keys
// are InputErrors naming the file and the dotted key) and lists the options
// with their defaults (`mpteb params --list`), so that what the reader
// accepts and what the user reads cannot drift apart.
//
//   struct Limits { double v = 0.4; bool strict = false; };
//   const OptionTable<Limits>& Table() {
//     static const auto* t = &(*new OptionTable<Limits>())
//         .Double("v", &Limits::v, "m/s", 0.0, 10.0, "speed limit")
//         .Bool("strict", &Limits::strict, "no tolerance");
//     return *t;
//   }
//   Table().Read(YamlMap(node, "file.yaml", "limits"), &limits);

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/yaml_util.h"

namespace mpteb {

// One option as `mpteb params --list` shows it.
struct OptionDoc {
  std::string key;            // dotted: "mpteb.give_way.range"
  std::string default_value;  // as YAML would write it
  std::string unit;           // "m", "s", "m/s", ...; empty: none
  std::string range;          // "[0, 100]", "true|false", "right|left"
  std::string help;           // one line
};

// The text OptionDoc uses for numbers (up to 6 significant digits) and
// ranges ("[0, inf)").
std::string FormatOptionValue(double value);
std::string FormatOptionRange(double min, double max);
// "a|b|c".
std::string JoinOptionChoices(const std::vector<std::string>& choices);
// Aligned columns: key, default, unit, range, help; one option a line.
std::string FormatOptionDocs(const std::vector<OptionDoc>& docs);

template <typename T>
class OptionTable {
 public:
  OptionTable() = default;
  OptionTable(const OptionTable&) = delete;
  OptionTable& operator=(const OptionTable&) = delete;

  OptionTable& Double(const char* key, double T::*member, const char* unit,
                      double min, double max, const char* help) {
    Entry e = MakeEntry(key, unit, FormatOptionRange(min, max), help);
    e.read = [key, member, min, max](const YamlMap& map, T* config) {
      config->*member = map.GetDouble(key, min, max);
    };
    e.show = [member](const T& c) { return FormatOptionValue(c.*member); };
    entries_.push_back(std::move(e));
    return *this;
  }
  // A double in (0, max]: for weights and scales, where 0 would be a
  // switch in disguise (switches are `enabled` keys).
  OptionTable& Positive(const char* key, double T::*member, const char* unit,
                        double max, const char* help) {
    Entry e = MakeEntry(key, unit, "(0, " + FormatOptionValue(max) + "]", help);
    e.read = [key, member, max](const YamlMap& map, T* config) {
      const double value = map.GetDouble(key, 0.0, max);
      if (!(value > 0.0)) {
        map.Fail(key, "expected a number in (0, " + FormatOptionValue(max) +
                          "], got 0 (switches are 'enabled' keys)");
      }
      config->*member = value;
    };
    e.show = [member](const T& c) { return FormatOptionValue(c.*member); };
    entries_.push_back(std::move(e));
    return *this;
  }
  OptionTable& Int(const char* key, int T::*member, const char* unit, int min,
                   int max, const char* help) {
    Entry e = MakeEntry(key, unit, FormatOptionRange(min, max), help);
    e.read = [key, member, min, max](const YamlMap& map, T* config) {
      config->*member = map.GetInt(key, min, max);
    };
    e.show = [member](const T& c) { return std::to_string(c.*member); };
    entries_.push_back(std::move(e));
    return *this;
  }
  OptionTable& Bool(const char* key, bool T::*member, const char* help) {
    Entry e = MakeEntry(key, "", "true|false", help);
    e.read = [key, member](const YamlMap& map, T* config) {
      config->*member = map.GetBool(key);
    };
    e.show = [member](const T& c) {
      return std::string(c.*member ? "true" : "false");
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  OptionTable& Enum(const char* key, std::string T::*member,
                    std::vector<std::string> allowed, const char* help) {
    Entry e = MakeEntry(key, "", JoinOptionChoices(allowed), help);
    e.read = [key, member, allowed](const YamlMap& map, T* config) {
      config->*member = map.GetEnum(key, allowed);
    };
    e.show = [member](const T& c) { return c.*member; };
    entries_.push_back(std::move(e));
    return *this;
  }
  // A nested map of options (`key: {...}`) read by `table` into the field
  // `member`.  `table` must outlive this one (tables are static).
  template <typename S>
  OptionTable& Group(const char* key, S T::*member,
                     const OptionTable<S>* table) {
    Entry e = MakeEntry(key, "", "", "");
    e.read = [key, member, table](const YamlMap& map, T* config) {
      if (!map.node()[key].IsMap() && !map.node()[key].IsNull()) {
        map.Fail(key, "expected a map with the keys " + table->KeyList());
      }
      table->Read(map.GetMap(key), &(config->*member));
    };
    e.describe = [member, table](const T& c, const std::string& prefix,
                                 std::vector<OptionDoc>* out) {
      table->Describe(c.*member, prefix, out);
    };
    entries_.push_back(std::move(e));
    return *this;
  }
  // A key that is read no more: its presence is an error that names what
  // replaced it (`instead`, e.g. "mpteb.people.samples_per_person").
  OptionTable& Renamed(const char* old_key, std::string instead) {
    renamed_.emplace_back(old_key, std::move(instead));
    return *this;
  }
  // A check across keys, run after reading; it reports through map.Fail.
  OptionTable& Check(std::function<void(const YamlMap&, const T&)> check) {
    checks_.push_back(std::move(check));
    return *this;
  }

  // Reads every key present in `map` into `config` (absent keys keep their
  // values).  InputError for a key that is neither an option, a renamed
  // key nor in `extra_keys` (which the caller reads itself), or a bad value.
  void Read(const YamlMap& map, T* config,
            const std::set<std::string>& extra_keys = {}) const {
    std::set<std::string> known = Keys();
    known.insert(extra_keys.begin(), extra_keys.end());
    for (const auto& [old_key, instead] : renamed_) known.insert(old_key);
    map.CheckKeys(known);
    for (const auto& [old_key, instead] : renamed_) {
      if (map.Has(old_key)) map.Fail(old_key, "renamed: use " + instead);
    }
    for (const Entry& e : entries_) {
      if (map.Has(e.key)) e.read(map, config);
    }
    for (const auto& check : checks_) check(map, *config);
  }

  // The option keys (groups by their own key), without renamed ones.
  std::set<std::string> Keys() const {
    std::set<std::string> keys;
    for (const Entry& e : entries_) keys.insert(e.key);
    return keys;
  }
  // "a, b, c" in table order, for messages.
  std::string KeyList() const {
    std::string list;
    for (const Entry& e : entries_) list += (list.empty() ? "" : ", ") + e.key;
    return list;
  }

  // Appends one OptionDoc per option (groups expanded), in table order,
  // with the values of `config` as defaults and `prefix` before each key
  // ("mpteb." for the mpteb section).
  void Describe(const T& config, const std::string& prefix,
                std::vector<OptionDoc>* out) const {
    for (const Entry& e : entries_) {
      if (e.describe) {
        e.describe(config, prefix + e.key + ".", out);
      } else {
        out->push_back(
            {prefix + e.key, e.show(config), e.unit, e.range, e.help});
      }
    }
  }

 private:
  struct Entry {
    std::string key;
    std::string unit;
    std::string range;
    std::string help;
    std::function<void(const YamlMap&, T*)> read;
    std::function<std::string(const T&)> show;
    std::function<void(const T&, const std::string&, std::vector<OptionDoc>*)>
        describe;  // groups only
  };
  static Entry MakeEntry(const char* key, const char* unit, std::string range,
                         const char* help) {
    Entry e;
    e.key = key;
    e.unit = unit;
    e.range = std::move(range);
    e.help = help;
    return e;
  }

  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, std::string>> renamed_;
  std::vector<std::function<void(const YamlMap&, const T&)>> checks_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_OPTIONS_H_
