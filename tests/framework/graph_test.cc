#include "framework/graph.h"

#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "gtest/gtest.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {
namespace {

TEST(Graph, AssignsIdsAndKeepsAddresses) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0, 0, 0);
  const double* a_data = a->data();
  for (int i = 0; i < 100; ++i) graph.AddVertex<VertexPose>(i, 0, 0);
  EXPECT_EQ(a->id(), 0);
  EXPECT_EQ(graph.vertices().back()->id(), 100);
  EXPECT_EQ(a->data(), a_data);  // no reallocation moved the block
  EXPECT_TRUE(graph.Contains(a));
}

TEST(Graph, ClearEdgesKeepsVertices) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0, 0, 0);
  VertexPose* b = graph.AddVertex<VertexPose>(1, 0, 0);
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(0.3);
  graph.AddEdge<EdgeShortestPath>(a, b);
  graph.AddEdge<EdgeTimeOptimal>(dt);
  EXPECT_EQ(graph.NumEdges(), 2);
  graph.ClearEdges();
  EXPECT_EQ(graph.NumEdges(), 0);
  EXPECT_EQ(graph.NumVertices(), 3);
  EXPECT_DOUBLE_EQ(b->x(), 1.0);
}

TEST(Graph, RejectsVertexOfAnotherGraph) {
  Graph graph, other;
  VertexPose* a = graph.AddVertex<VertexPose>(0, 0, 0);
  VertexPose* foreign = other.AddVertex<VertexPose>(1, 0, 0);
  // Same id as `a`, different graph.
  EXPECT_EQ(foreign->id(), a->id());
  EXPECT_FALSE(graph.Contains(foreign));
  EXPECT_DEATH(graph.AddEdge<EdgeShortestPath>(a, foreign), "not in this graph");
  VertexPose loose(2, 0, 0);
  EXPECT_DEATH(graph.AddEdge<EdgeShortestPath>(a, &loose), "not in this graph");
}

TEST(Graph, RemoveVertexOnlyWhenUnused) {
  Graph graph;
  VertexPose* a = graph.AddVertex<VertexPose>(0, 0, 0);
  VertexPose* b = graph.AddVertex<VertexPose>(1, 0, 0);
  VertexPose* c = graph.AddVertex<VertexPose>(2, 0, 0);
  graph.AddEdge<EdgeShortestPath>(a, b);
  EXPECT_DEATH(graph.RemoveVertex(b), "used by edge");
  graph.RemoveVertex(c);
  EXPECT_EQ(graph.NumVertices(), 2);
  EXPECT_TRUE(graph.Contains(a));
  EXPECT_TRUE(graph.Contains(b));
  // Ids stay unique after a removal.
  EXPECT_EQ(graph.AddVertex<VertexPose>(3, 0, 0)->id(), 3);
}

}  // namespace
}  // namespace mpteb
