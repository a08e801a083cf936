#ifndef MPTEB_FRAMEWORK_YAML_INCLUDE_H_
#define MPTEB_FRAMEWORK_YAML_INCLUDE_H_

#include <string>

#include "yaml-cpp/yaml.h"

namespace mpteb {

// A map may start from other files: a root key `include: FILE` or
// `include: [FILE, ...]` (paths relative to `base_directory`, the including
// file's folder) merges those files in order (MergeYaml: maps key by key,
// anything else replaced), then the map's own keys on top; the `include`
// key itself is dropped.  Included files may include others.  For
// parameter files that cite a preset:
//
//   include: [../table1_params.yaml, ../presets/paper_eq8.yaml]
//   mpteb: {give_way: {enabled: true}}
//
// InputError (naming `source`) for a missing file, a value that is not a
// file name or list of them, or a file that includes itself.  A node that
// is not a map is returned as it is.
YAML::Node ResolveYamlIncludes(const YAML::Node& node,
                               const std::string& base_directory,
                               const std::string& source);

// LoadYamlFile(path) with its includes resolved relative to its folder.
YAML::Node LoadYamlFileWithIncludes(const std::string& path);

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_YAML_INCLUDE_H_
