// Uses the installed headers and libraries: registers the built-in edges,
// optimises a one-interval problem and prints the edge names.
#include <cstdio>

#include "edges/builtin_edges.h"
#include "edges/edge_time_optimal.h"
#include "framework/graph.h"
#include "framework/optimizer.h"

int main() {
  mpteb::EdgeRegistry registry;
  mpteb::RegisterBuiltinEdges(&registry);
  mpteb::Graph graph;
  auto* dt = graph.AddVertex<mpteb::VertexTimeDiff>(0.5, 0.1);
  graph.AddEdge<mpteb::EdgeTimeOptimal>(dt);
  const mpteb::OptimizerResult result = mpteb::Optimizer().Optimize(&graph);
  std::printf("edges: %s\n", registry.NamesList().c_str());
  std::printf("dt: %.3f\n", dt->dt());
  return result.usable() && dt->dt() < 0.11 ? 0 : 1;
}
