#ifndef MPTEB_FRAMEWORK_GRAPH_H_
#define MPTEB_FRAMEWORK_GRAPH_H_

#include <memory>
#include <utility>
#include <vector>

#include "framework/edge.h"
#include "framework/vertex.h"

namespace mpteb {

// Owns vertices and edges.  Vertices keep their addresses for the graph's
// life; edges can be cleared on their own, because the TEB outer loop
// rebuilds every edge on each iteration around the same vertices.
class Graph {
 public:
  Graph() = default;
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  // Takes ownership; the vertex's id is its index in vertices() (ids are
  // 0 .. NumVertices() - 1 at all times).  Returns the raw pointer.
  template <typename V, typename... Args>
  V* AddVertex(Args&&... args) {
    auto vertex = std::make_unique<V>(std::forward<Args>(args)...);
    V* raw = vertex.get();
    AddVertex(std::move(vertex));
    return raw;
  }
  VertexBase* AddVertex(std::unique_ptr<VertexBase> vertex);

  // Takes ownership.  Every vertex of the edge must belong to this graph.
  template <typename E, typename... Args>
  E* AddEdge(Args&&... args) {
    auto edge = std::make_unique<E>(std::forward<Args>(args)...);
    E* raw = edge.get();
    AddEdge(std::move(edge));
    return raw;
  }
  EdgeBase* AddEdge(std::unique_ptr<EdgeBase> edge);

  // Removes a vertex that no edge uses (CHECKed).  The vertices after it
  // keep their order and addresses; their ids go down by one.
  void RemoveVertex(VertexBase* vertex);

  void ClearEdges() { edges_.clear(); }
  void Clear();

  bool Contains(const VertexBase* vertex) const;
  const std::vector<std::unique_ptr<VertexBase>>& vertices() const {
    return vertices_;
  }
  const std::vector<std::unique_ptr<EdgeBase>>& edges() const {
    return edges_;
  }
  int NumVertices() const { return static_cast<int>(vertices_.size()); }
  int NumEdges() const { return static_cast<int>(edges_.size()); }

 private:
  std::vector<std::unique_ptr<VertexBase>> vertices_;
  std::vector<std::unique_ptr<EdgeBase>> edges_;
};

}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_GRAPH_H_
