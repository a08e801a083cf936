#include "framework/yaml_util.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "framework/input_error.h"

namespace mpteb {
namespace {

std::string FormatRange(double min, double max) {
  std::ostringstream out;
  out << "[" << min << ", " << max << "]";
  return out.str();
}

int EditDistance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The dotted path of `key` under `path`, as YamlMap::KeyPath writes it.
std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void CheckDuplicates(const YAML::Node& node, const std::string& source,
                     const std::string& path, int depth) {
  // yaml-cpp's parser nests deeper than this only for adversarial input;
  // the walk is recursive.
  if (depth > kMaxYamlDepth) {
    throw InputError(source + ": key '" + path + "': nested deeper than " +
                     std::to_string(kMaxYamlDepth) + " levels");
  }
  if (node.IsSequence()) {
    int i = 0;
    for (const YAML::Node& item : node) {
      CheckDuplicates(item, source, path + "[" + std::to_string(i++) + "]",
                      depth + 1);
    }
  } else if (node.IsMap()) {
    std::map<std::string, int> lines;  // key -> line (1-based)
    for (const auto& item : node) {
      // yaml-cpp accepts a map or a list as a key ("? [a, b]: 1"), which
      // no reader expects (as<std::string>() then throws a bare
      // YAML::BadConversion; found by tests/fuzz).
      if (!item.first.IsScalar()) {
        throw InputError(source + ": line " +
                         std::to_string(item.first.Mark().line + 1) +
                         ": a key " +
                         (path.empty() ? std::string("of the document")
                                       : "under '" + path + "'") +
                         " is a map or a list, not a name");
      }
      const std::string& key = item.first.Scalar();
      const int line = item.first.Mark().line + 1;
      const auto [it, inserted] = lines.emplace(key, line);
      if (!inserted) {
        throw InputError(source + ": line " + std::to_string(line) + ": key '" +
                         Child(path, key) + "' appears twice (first at line " +
                         std::to_string(it->second) + ")");
      }
      CheckDuplicates(item.second, source, Child(path, key), depth + 1);
    }
  }
}

}  // namespace

void CheckNoDuplicateKeys(const YAML::Node& node, const std::string& source) {
  CheckDuplicates(node, source, "", 0);
}

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  // yaml-cpp's recursive descent overflows the stack on deep enough
  // nesting; no user file nests anywhere near this.
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') {
      if (++depth > kMaxYamlDepth) {
        throw InputError(source + ": nested deeper than " +
                         std::to_string(kMaxYamlDepth) + " levels");
      }
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": YAML syntax error at line " +
                     std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  CheckNoDuplicateKeys(node, source);
  return node;
}

YAML::Node LoadYamlFile(const std::string& path) {
  // Not a device or a fifo, which could be read for ever.
  std::error_code error;
  if (std::filesystem::exists(path, error) &&
      !std::filesystem::is_regular_file(path, error)) {
    throw InputError(path + ": not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseYaml(text.str(), path);
}

YamlMap::YamlMap(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)),
      path_(std::move(path)) {
  if (node_.IsNull()) node_ = YAML::Node(YAML::NodeType::Map);
  if (!node_.IsMap()) {
    throw InputError(source_ + ": " +
                     (path_.empty() ? std::string("the document")
                                    : "key '" + path_ + "'") +
                     ": expected a map of keys");
  }
}

bool YamlMap::Has(const std::string& key) const {
  return static_cast<bool>(node_[key]);
}

std::string YamlMap::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlMap::Fail(const std::string& key, const std::string& what) const {
  throw InputError(source_ + ": key '" + KeyPath(key) + "': " + what);
}

YAML::Node YamlMap::Child(const std::string& key) const {
  YAML::Node child = node_[key];
  if (!child) Fail(key, "missing (required)");
  return child;
}

double YamlMap::GetDouble(const std::string& key, double min,
                          double max) const {
  const YAML::Node child = Child(key);
  double value = 0.0;
  if (!child.IsScalar() || !YAML::convert<double>::decode(child, value)) {
    Fail(key, "expected a number in " + FormatRange(min, max));
  }
  if (!std::isfinite(value)) {
    Fail(key, "expected a finite number in " + FormatRange(min, max) +
                  ", got " + child.as<std::string>());
  }
  if (value < min || value > max) {
    Fail(key, "expected a number in " + FormatRange(min, max) + ", got " +
                  child.as<std::string>());
  }
  return value;
}

double YamlMap::GetDouble(const std::string& key, double default_value,
                          double min, double max) const {
  return Has(key) ? GetDouble(key, min, max) : default_value;
}

int YamlMap::GetInt(const std::string& key, int min, int max) const {
  const YAML::Node child = Child(key);
  long long value = 0;
  if (!child.IsScalar() || !YAML::convert<long long>::decode(child, value)) {
    Fail(key, "expected a whole number in " + FormatRange(min, max));
  }
  if (value < min || value > max) {
    Fail(key, "expected a whole number in " + FormatRange(min, max) +
                  ", got " + child.as<std::string>());
  }
  return static_cast<int>(value);
}

int YamlMap::GetInt(const std::string& key, int default_value, int min,
                    int max) const {
  return Has(key) ? GetInt(key, min, max) : default_value;
}

bool YamlMap::GetBool(const std::string& key) const {
  const YAML::Node child = Child(key);
  bool value = false;
  if (!child.IsScalar() || !YAML::convert<bool>::decode(child, value)) {
    Fail(key, "expected true or false");
  }
  return value;
}

bool YamlMap::GetBool(const std::string& key, bool default_value) const {
  return Has(key) ? GetBool(key) : default_value;
}

std::string YamlMap::GetString(const std::string& key) const {
  const YAML::Node child = Child(key);
  if (!child.IsScalar()) Fail(key, "expected a string");
  return child.as<std::string>();
}

std::string YamlMap::GetString(const std::string& key,
                               const std::string& default_value) const {
  return Has(key) ? GetString(key) : default_value;
}

std::string YamlMap::GetEnum(const std::string& key,
                             const std::vector<std::string>& allowed) const {
  const std::string value = GetString(key);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Fail(key, "expected one of {" + list + "}, got '" + value + "'");
  }
  return value;
}

std::string YamlMap::GetEnum(const std::string& key,
                             const std::vector<std::string>& allowed,
                             const std::string& default_value) const {
  return Has(key) ? GetEnum(key, allowed) : default_value;
}

std::vector<double> YamlMap::GetDoubles(const std::string& key,
                                        int size) const {
  const YAML::Node child = Child(key);
  const std::string expected =
      size < 0 ? std::string("a list of numbers")
               : "a list of " + std::to_string(size) + " numbers";
  if (!child.IsSequence()) Fail(key, "expected " + expected);
  if (size >= 0 && static_cast<int>(child.size()) != size) {
    Fail(key, "expected " + expected + ", got " +
                  std::to_string(child.size()));
  }
  std::vector<double> values;
  for (const YAML::Node& item : child) {
    double value = 0.0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, value) ||
        !std::isfinite(value)) {
      Fail(key, "expected " + expected + " (all finite)");
    }
    values.push_back(value);
  }
  return values;
}

std::vector<std::vector<double>> YamlMap::GetDoubleTuples(
    const std::string& key, int size) const {
  const YAML::Node child = Child(key);
  if (!child.IsSequence()) {
    Fail(key, "expected a list of [" + std::to_string(size) +
                  " numbers] entries");
  }
  std::vector<std::vector<double>> tuples;
  for (size_t i = 0; i < child.size(); ++i) {
    // Read each item through a one-key map so its messages say "key[i]".
    const std::string item_key = key + "[" + std::to_string(i) + "]";
    YAML::Node wrapper(YAML::NodeType::Map);
    wrapper[item_key] = child[i];
    tuples.push_back(YamlMap(wrapper, source_, path_).GetDoubles(item_key, size));
  }
  return tuples;
}

YamlMap YamlMap::GetMap(const std::string& key) const {
  return YamlMap(Child(key), source_, KeyPath(key));
}

std::vector<YamlMap> YamlMap::GetMapSequence(const std::string& key) const {
  const YAML::Node child = Child(key);
  if (!child.IsSequence()) Fail(key, "expected a list of maps");
  std::vector<YamlMap> maps;
  for (size_t i = 0; i < child.size(); ++i) {
    maps.emplace_back(child[i], source_,
                      KeyPath(key) + "[" + std::to_string(i) + "]");
  }
  return maps;
}

void YamlMap::CheckKeys(const std::set<std::string>& known) const {
  const std::vector<std::string> known_list(known.begin(), known.end());
  for (const auto& item : node_) {
    const std::string key = item.first.as<std::string>();
    if (known.count(key) != 0) continue;
    const std::string nearest = NearestName(key, known_list);
    Fail(key, "unknown key" +
                  (nearest.empty() ? std::string()
                                   : " (did you mean '" + nearest + "'?)"));
  }
}

std::string NearestName(const std::string& name,
                        const std::vector<std::string>& known) {
  std::string best;
  int best_distance = std::numeric_limits<int>::max();
  for (const std::string& candidate : known) {
    const int d = EditDistance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // Suggest only what is plausibly a typo.
  const int limit = std::max<int>(2, static_cast<int>(name.size()) / 3);
  return best_distance <= limit ? best : std::string();
}

YAML::Node MergeYaml(const YAML::Node& base, const YAML::Node& over) {
  if (!over || over.IsNull()) return YAML::Clone(base);
  if (!base || base.IsNull() || !base.IsMap() || !over.IsMap()) {
    return YAML::Clone(over);
  }
  YAML::Node out = YAML::Clone(base);
  for (const auto& item : over) {
    const std::string key = item.first.as<std::string>();
    out[key] = MergeYaml(out[key], item.second);
  }
  return out;
}

}  // namespace mpteb
