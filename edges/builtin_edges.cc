#include "edges/builtin_edges.h"

#include <memory>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

template <typename E, typename... VertexTypes, size_t... I>
std::unique_ptr<EdgeBase> MakeEdge(const std::vector<VertexBase*>& v,
                                   std::index_sequence<I...>) {
  return std::make_unique<E>(static_cast<VertexTypes*>(v[I])...);
}

// Registers edge type E whose constructor takes VertexTypes*... (default
// parameters).
template <typename E, typename... VertexTypes>
void RegisterSimple(EdgeRegistry* registry, const std::string& description) {
  EdgeTypeInfo info;
  info.name = E::kName;
  info.group = E::kGroup;
  info.vertex_types = {VertexTypes::kTypeName...};
  info.description = description;
  info.factory = [](const std::vector<VertexBase*>& v) {
    CHECK_EQ(v.size(), sizeof...(VertexTypes));
    return MakeEdge<E, VertexTypes...>(v, std::index_sequence_for<VertexTypes...>());
  };
  registry->Register(std::move(info));
}

}  // namespace

void RegisterBuiltinEdges(EdgeRegistry* registry) {
  CHECK(registry != nullptr);
  RegisterSimple<EdgeTimeOptimal, VertexTimeDiff>(
      registry, "time optimality: e = dT");
  RegisterSimple<EdgeShortestPath, VertexPose, VertexPose>(
      registry, "path length: e = |p_{i+1} - p_i|");
}

const EdgeRegistry& BuiltinEdgeRegistry() {
  static const EdgeRegistry* const registry = [] {
    auto* r = new EdgeRegistry();
    RegisterBuiltinEdges(r);
    return r;
  }();
  return *registry;
}

}  // namespace mpteb
