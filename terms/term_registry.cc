#include "terms/term_registry.h"

#include <utility>

#include "glog/logging.h"

namespace mpteb {

void TermRegistry::Register(TermInfo info) {
  CHECK(!info.name.empty()) << "a term needs a name";
  CHECK(info.read && info.describe)
      << "term '" << info.name << "' needs read and describe";
  CHECK(terms_.count(info.name) == 0)
      << "term '" << info.name << "' registered twice";
  const std::string name = info.name;
  terms_.emplace(name, std::move(info));
}

bool TermRegistry::Contains(const std::string& name) const {
  return terms_.count(name) != 0;
}

const TermInfo* TermRegistry::Find(const std::string& name) const {
  const auto it = terms_.find(name);
  return it == terms_.end() ? nullptr : &it->second;
}

const TermInfo& TermRegistry::Get(const std::string& name) const {
  const TermInfo* info = Find(name);
  CHECK(info != nullptr) << "unknown term '" << name
                         << "'; known: " << NamesList();
  return *info;
}

std::vector<std::string> TermRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& entry : terms_) names.push_back(entry.first);
  return names;
}

std::string TermRegistry::NamesList() const {
  std::string list;
  for (const auto& entry : terms_) {
    list += (list.empty() ? "" : ", ") + entry.first;
  }
  return list;
}

std::vector<std::string> TermRegistry::EdgeTypes() const {
  std::vector<std::string> types;
  for (const auto& entry : terms_) {
    if (!entry.second.edge_type.empty()) {
      types.push_back(entry.second.edge_type);
    }
  }
  return types;
}

std::unique_ptr<SocialTerm> MakeTerm(const TermRegistry& registry,
                                     const std::string& name,
                                     const YAML::Node& section,
                                     const std::string& source) {
  return registry.Get(name).read(YamlMap(section, source, name)).build();
}

}  // namespace mpteb
