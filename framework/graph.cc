#include "framework/graph.h"

#include <algorithm>

#include "glog/logging.h"

namespace mpteb {

VertexBase* Graph::AddVertex(std::unique_ptr<VertexBase> vertex) {
  CHECK(vertex != nullptr);
  CHECK(vertex->owner() == nullptr) << "vertex already in a graph";
  vertex->set_id(static_cast<int>(vertices_.size()));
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
  const auto position = vertices_.begin() + vertex->id();
  CHECK(position->get() == vertex);
  // The vertices after it move up one place and take their new positions
  // as ids, so that ids stay 0 .. NumVertices() - 1 however many vertices
  // a band has inserted and removed over a run (the solver sizes its
  // id-indexed scratch by the largest id).
  for (auto it = vertices_.erase(position); it != vertices_.end(); ++it) {
    (*it)->set_id((*it)->id() - 1);
  }
}

void Graph::Clear() {
  edges_.clear();
  vertices_.clear();
}

}  // namespace mpteb
