#ifndef MPTEB_VERTICES_VERTEX_FACTORY_H_
#define MPTEB_VERTICES_VERTEX_FACTORY_H_

#include <memory>
#include <string>
#include <vector>

#include "framework/vertex.h"

namespace mpteb {

// A default-constructed vertex of the named type ("pose", "time_diff",
// "human"), for generic code such as the tests that walk every registered
// edge.  CHECK-fails for an unknown name.
std::unique_ptr<VertexBase> CreateVertex(const std::string& type_name);

std::vector<std::string> VertexTypeNames();

}  // namespace mpteb

#endif  // MPTEB_VERTICES_VERTEX_FACTORY_H_
