#ifndef MPTEB_FRAMEWORK_YAML_UTIL_H_
#define MPTEB_FRAMEWORK_YAML_UTIL_H_

#include <limits>
#include <set>
#include <string>
#include <vector>

#include "yaml-cpp/yaml.h"

namespace mpteb {

// Checked reading of user YAML.  Every failure throws InputError with a
// message of the form "<source>: key '<path>': <what was expected>", where
// source is the file name and path the dotted key path (e.g.
// "robot.max_vel_x").

// Loads a YAML file; a missing file, a syntax error or a key given twice in
// one map (yaml-cpp keeps the first silently) is an InputError naming the
// file, the line and the dotted key.
YAML::Node LoadYamlFile(const std::string& path);
// The same for text (`source` names it in messages).
YAML::Node ParseYaml(const std::string& text, const std::string& source);
// InputError "<source>: line L: key 'a.b' appears twice (first at line M)"
// for the first map of `node` (parsed, so with marks) holding a key twice.
void CheckNoDuplicateKeys(const YAML::Node& node, const std::string& source);
// Nesting (maps and sequences) beyond this is refused.
constexpr int kMaxYamlDepth = 64;

// A cursor on one YAML map: remembers the file and the key path so that
// errors can name them.
class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string source, std::string path = "");

  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;

  // Dotted path of a child key, for messages.
  std::string KeyPath(const std::string& key) const;
  // "<source>: key '<path.key>': <what>"
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;

  // Scalars.  The optional forms return the default when the key is absent;
  // a present key with a bad value is always an error.  NaN and infinity are
  // rejected everywhere.
  double GetDouble(const std::string& key,
                   double min = -std::numeric_limits<double>::infinity(),
                   double max = std::numeric_limits<double>::infinity()) const;
  double GetDouble(const std::string& key, double default_value, double min,
                   double max) const;
  int GetInt(const std::string& key, int min, int max) const;
  int GetInt(const std::string& key, int default_value, int min,
             int max) const;
  bool GetBool(const std::string& key) const;
  bool GetBool(const std::string& key, bool default_value) const;
  std::string GetString(const std::string& key) const;
  std::string GetString(const std::string& key,
                        const std::string& default_value) const;
  // A string that must be one of `allowed`.
  std::string GetEnum(const std::string& key,
                      const std::vector<std::string>& allowed) const;
  std::string GetEnum(const std::string& key,
                      const std::vector<std::string>& allowed,
                      const std::string& default_value) const;
  // A sequence of exactly `size` finite numbers (size < 0: any length).
  std::vector<double> GetDoubles(const std::string& key, int size) const;
  // A list of such lists ([[x, y], ...]); an error names the item as
  // "key[i]".
  std::vector<std::vector<double>> GetDoubleTuples(const std::string& key,
                                                   int size) const;

  YamlMap GetMap(const std::string& key) const;
  // Child maps of a sequence of maps.
  std::vector<YamlMap> GetMapSequence(const std::string& key) const;

  // Every key of this map must be in `known`; an unknown key is an error that
  // suggests the nearest known key.
  void CheckKeys(const std::set<std::string>& known) const;

 private:
  YAML::Node Child(const std::string& key) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

// `over` merged into a copy of `base`: maps merge key by key (recursively),
// anything else in `over` replaces what `base` has.  A null `over` gives a
// copy of `base`.
YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& over);

// The known name closest to `name` in edit distance, or "" when none is
// reasonably close.  Used for "did you mean" hints.
std::string NearestName(const std::string& name,
                        const std::vector<std::string>& known);

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_YAML_UTIL_H_
