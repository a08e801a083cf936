#include "framework/graph.h"

#include <vector>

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
  EXPECT_EQ(graph.AddVertex<VertexPose>(3, 0, 0)->id(), 2);
}

TEST(Graph, IdsStayTheVerticesPositions) {
  // A band inserts and removes poses every planning cycle; the ids must not
  // grow with the run (the solver's scratch is sized by the largest).
  Graph graph;
  std::vector<VertexPose*> poses;
  for (int i = 0; i < 10; ++i) {
    poses.push_back(graph.AddVertex<VertexPose>(i, 0, 0));
  }
  for (int cycle = 0; cycle < 1000; ++cycle) {
    const int removed = (cycle * 7) % static_cast<int>(poses.size());
    graph.RemoveVertex(poses[removed]);
    poses.erase(poses.begin() + removed);
    poses.push_back(graph.AddVertex<VertexPose>(cycle, 1.0, 0));
  }
  ASSERT_EQ(graph.NumVertices(), 10);
  for (int i = 0; i < graph.NumVertices(); ++i) {
    EXPECT_EQ(graph.vertices()[i]->id(), i);
  }
  // The order of insertion is kept, and so are the addresses.
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(graph.vertices()[i].get(), poses[i]);
  }
  EXPECT_DOUBLE_EQ(poses.back()->x(), 999.0);
}

}  // namespace
}  // namespace mpteb
