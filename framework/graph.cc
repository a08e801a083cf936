#include "framework/graph.h"

#include <algorithm>

#include "glog/logging.h"

namespace mpteb {

VertexBase* Graph::AddVertex(std::unique_ptr<VertexBase> vertex) {
  CHECK(vertex != nullptr);
  CHECK(vertex->owner() == nullptr) << "vertex already in a graph";
  vertex->set_id(next_id_++);
  vertex->set_owner(this);
  vertices_.push_back(std::move(vertex));
  return vertices_.back().get();
}

EdgeBase* Graph::AddEdge(std::unique_ptr<EdgeBase> edge) {
  CHECK(edge != nullptr);
  // Cheap ownership check (each vertex knows its graph): a vertex of
  // another graph would make the solver read memory this graph does not
  // own.
  for (const VertexBase* v : edge->vertices()) {
    CHECK(Contains(v)) << edge->Name() << ": vertex " << v->id()
                       << " is not in this graph";
  }
  edges_.push_back(std::move(edge));
  return edges_.back().get();
}

bool Graph::Contains(const VertexBase* vertex) const {
  return vertex != nullptr && vertex->owner() == this;
}

void Graph::RemoveVertex(VertexBase* vertex) {
  CHECK(Contains(vertex));
  for (const auto& edge : edges_) {
    for (const VertexBase* v : edge->vertices()) {
      CHECK(v != vertex) << "vertex " << vertex->id() << " is used by edge "
                         << edge->Name();
    }
  }
  vertices_.erase(std::find_if(
      vertices_.begin(), vertices_.end(),
      [vertex](const std::unique_ptr<VertexBase>& v) { return v.get() == vertex; }));
}

void Graph::Clear() {
  edges_.clear();
  vertices_.clear();
}

}  // namespace mpteb
