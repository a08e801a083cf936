#ifndef MPTEB_SIM_YAML_HELPERS_H_
#define MPTEB_SIM_YAML_HELPERS_H_

// Readers for the simulator's YAML shapes that framework/yaml_util.h does not
// cover (points and lists of points), with the same "<file>: key '<path>':"
// messages.

#include <string>
#include <vector>

#include "Eigen/Core"
#include "framework/yaml_util.h"

namespace mpteb {
namespace sim {

// [x, y]
Eigen::Vector2d GetPoint(const YamlMap& map, const std::string& key);
// [[x, y], [x, y], ...] with at least min_count points.
std::vector<Eigen::Vector2d> GetPoints(const YamlMap& map,
                                       const std::string& key, int min_count);
// The directory part of a file path ("" -> "."), to resolve relative paths.
std::string DirectoryOf(const std::string& path);
// `path` relative to `base_dir` unless it is absolute.
std::string ResolvePath(const std::string& base_dir, const std::string& path);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_YAML_HELPERS_H_
