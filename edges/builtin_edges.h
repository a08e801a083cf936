#ifndef MPTEB_EDGES_BUILTIN_EDGES_H_
#define MPTEB_EDGES_BUILTIN_EDGES_H_

#include "framework/edge_registry.h"

namespace mpteb {

// Registers every edge type of this library.  Call once per registry; there
// is deliberately no static registration.
void RegisterBuiltinEdges(EdgeRegistry* registry);

// A registry with the built-in edges, made on first use.
const EdgeRegistry& BuiltinEdgeRegistry();

}  // namespace mpteb

#endif  // MPTEB_EDGES_BUILTIN_EDGES_H_
