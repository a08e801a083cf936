#include "framework/yaml_include.h"

#include <filesystem>
#include <vector>

#include "framework/input_error.h"
#include "framework/yaml_util.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

constexpr char kIncludeKey[] = "include";

YAML::Node Resolve(const YAML::Node& node, const std::string& base_directory,
                   const std::string& source, std::vector<std::string>* chain);

YAML::Node LoadIncluded(const std::string& path,
                        std::vector<std::string>* chain) {
  const std::string canonical = fs::weakly_canonical(path).string();
  for (const std::string& open : *chain) {
    if (open == canonical) {
      throw InputError(path + ": includes itself (through " + chain->back() +
                       ")");
    }
  }
  chain->push_back(canonical);
  const YAML::Node node = Resolve(
      LoadYamlFile(path), fs::path(path).parent_path().string(), path, chain);
  chain->pop_back();
  return node;
}

YAML::Node Resolve(const YAML::Node& node, const std::string& base_directory,
                   const std::string& source, std::vector<std::string>* chain) {
  if (!node || !node.IsMap() || !node[kIncludeKey]) return node;
  const YAML::Node include = node[kIncludeKey];
  std::vector<std::string> files;
  if (include.IsScalar()) {
    files.push_back(include.as<std::string>());
  } else if (include.IsSequence()) {
    for (const YAML::Node& item : include) {
      if (!item.IsScalar()) {
        files.clear();
        break;
      }
      files.push_back(item.as<std::string>());
    }
  }
  if (files.empty()) {
    throw InputError(source + ": key '" + kIncludeKey +
                     "': expected a file name or a non-empty list of them");
  }
  YAML::Node merged(YAML::NodeType::Map);
  for (const std::string& file : files) {
    fs::path path = file;
    if (path.is_relative()) path = fs::path(base_directory) / path;
    std::error_code error;  // a path that cannot be looked at is no file
    if (!fs::is_regular_file(path, error)) {
      throw InputError(source + ": key '" + kIncludeKey + "': no file '" +
                       path.lexically_normal().string() + "'");
    }
    merged = MergeYaml(merged,
                       LoadIncluded(path.lexically_normal().string(), chain));
  }
  YAML::Node own(YAML::NodeType::Map);
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    if (key != kIncludeKey) own[key] = item.second;
  }
  return MergeYaml(merged, own);
}

}  // namespace

YAML::Node ResolveYamlIncludes(const YAML::Node& node,
                               const std::string& base_directory,
                               const std::string& source) {
  std::vector<std::string> chain;
  return Resolve(node, base_directory, source, &chain);
}

YAML::Node LoadYamlFileWithIncludes(const std::string& path) {
  std::vector<std::string> chain = {fs::weakly_canonical(path).string()};
  return Resolve(LoadYamlFile(path), fs::path(path).parent_path().string(),
                 path, &chain);
}

}  // namespace mpteb
