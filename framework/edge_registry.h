#ifndef MPTEB_FRAMEWORK_EDGE_REGISTRY_H_
#define MPTEB_FRAMEWORK_EDGE_REGISTRY_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/edge.h"
#include "framework/vertex.h"

namespace mpteb {

// What the registry knows of one edge type.
struct EdgeTypeInfo {
  // snake_case registry name, equal to the edge's Name() ("velocity").
  std::string name;
  // Group for reports ("kinematics", "obstacle", "social", ...).
  std::string group;
  // TypeName() of each vertex the edge connects, in order.
  std::vector<std::string> vertex_types;
  // One-line description for --help style listings.
  std::string description;
  // Makes an edge with default parameters on the given vertices (which match
  // vertex_types).  Tests walk every edge type through this.
  std::function<std::unique_ptr<EdgeBase>(const std::vector<VertexBase*>&)>
      factory;
};

// Name -> edge type.  Filled explicitly (RegisterBuiltinEdges() in edges/,
// or a user's own Register calls); there are no static initialisers, so
// nothing is lost under static linking.
class EdgeRegistry {
 public:
  // CHECK-fails on a duplicate or empty name, or a missing factory.
  void Register(EdgeTypeInfo info);

  bool Contains(const std::string& name) const;
  // CHECK-fails for an unknown name; use Find() for user input.
  const EdgeTypeInfo& Get(const std::string& name) const;
  const EdgeTypeInfo* Find(const std::string& name) const;
  // Sorted.
  std::vector<std::string> Names() const;
  // "a, b, c": for error messages about unknown names.
  std::string NamesList() const;

  // Creates an edge with default parameters; CHECKs that the vertices' types
  // match the registered ones.
  std::unique_ptr<EdgeBase> Create(const std::string& name,
                                   const std::vector<VertexBase*>& vertices) const;

 private:
  std::map<std::string, EdgeTypeInfo> types_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_EDGE_REGISTRY_H_
