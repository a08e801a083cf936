#include "framework/edge_registry.h"

#include <cstring>

#include "glog/logging.h"

namespace mpteb {

void EdgeRegistry::Register(EdgeTypeInfo info) {
  CHECK(!info.name.empty());
  CHECK(info.factory) << info.name << ": no factory";
  CHECK(!info.vertex_types.empty()) << info.name << ": no vertex types";
  const std::string name = info.name;
  const bool inserted = types_.emplace(name, std::move(info)).second;
  CHECK(inserted) << "edge type registered twice: " << name;
}

bool EdgeRegistry::Contains(const std::string& name) const {
  return types_.count(name) != 0;
}

const EdgeTypeInfo& EdgeRegistry::Get(const std::string& name) const {
  const EdgeTypeInfo* info = Find(name);
  CHECK(info != nullptr) << "unknown edge type '" << name
                         << "'; known: " << NamesList();
  return *info;
}

const EdgeTypeInfo* EdgeRegistry::Find(const std::string& name) const {
  auto it = types_.find(name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> EdgeRegistry::Names() const {
  std::vector<std::string> names;
  for (const auto& entry : types_) names.push_back(entry.first);
  return names;
}

std::string EdgeRegistry::NamesList() const {
  std::string list;
  for (const auto& entry : types_) {
    if (!list.empty()) list += ", ";
    list += entry.first;
  }
  return list;
}

std::unique_ptr<EdgeBase> EdgeRegistry::Create(
    const std::string& name, const std::vector<VertexBase*>& vertices) const {
  const EdgeTypeInfo& info = Get(name);
  CHECK_EQ(vertices.size(), info.vertex_types.size()) << name;
  for (size_t i = 0; i < vertices.size(); ++i) {
    CHECK(vertices[i] != nullptr);
    CHECK_EQ(std::string(vertices[i]->TypeName()), info.vertex_types[i])
        << name << ": vertex " << i;
  }
  std::unique_ptr<EdgeBase> edge = info.factory(vertices);
  CHECK(edge != nullptr);
  CHECK_EQ(std::string(edge->Name()), name);
  return edge;
}

}  // namespace mpteb
