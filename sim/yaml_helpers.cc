#include "sim/yaml_helpers.h"

#include <cmath>

namespace mpteb {
namespace sim {

Eigen::Vector2d GetPoint(const YamlMap& map, const std::string& key) {
  const std::vector<double> v = map.GetDoubles(key, 2);
  return Eigen::Vector2d(v[0], v[1]);
}

std::vector<Eigen::Vector2d> GetPoints(const YamlMap& map,
                                       const std::string& key, int min_count) {
  if (!map.Has(key)) map.Fail(key, "missing (required)");
  const YAML::Node node = map.node()[key];
  const std::string expected = "expected a list of at least " +
                               std::to_string(min_count) +
                               " points [x, y] (metres)";
  if (!node.IsSequence() || static_cast<int>(node.size()) < min_count) {
    map.Fail(key, expected);
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(node.size());
  for (size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    double x = 0.0;
    double y = 0.0;
    if (!item.IsSequence() || item.size() != 2 || !item[0].IsScalar() ||
        !item[1].IsScalar() || !YAML::convert<double>::decode(item[0], x) ||
        !YAML::convert<double>::decode(item[1], y) || !std::isfinite(x) ||
        !std::isfinite(y)) {
      map.Fail(key, expected + "; item " + std::to_string(i) +
                        " is not two finite numbers");
    }
    points.emplace_back(x, y);
  }
  return points;
}

std::string DirectoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string ResolvePath(const std::string& base_dir, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return base_dir + "/" + path;
}

}  // namespace sim
}  // namespace mpteb
