// Uses the installed headers and libraries: registers the built-in edges,
// optimises a one-interval problem and prints the edge names.
#include <cstdio>

#include "edges/builtin_edges.h"
#include "edges/edge_time_optimal.h"
#include "framework/graph.h"
#include "framework/optimizer.h"
#include "planners/teb_planner.h"
#include "predictors/constant_velocity_predictor.h"
#include "sim/robot.h"

int main() {
  mpteb::EdgeRegistry registry;
  mpteb::RegisterBuiltinEdges(&registry);
  mpteb::Graph graph;
  auto* dt = graph.AddVertex<mpteb::VertexTimeDiff>(0.5, 0.1);
  graph.AddEdge<mpteb::EdgeTimeOptimal>(dt);
  const mpteb::OptimizerResult result = mpteb::Optimizer().Optimize(&graph);
  std::printf("edges: %s\n", registry.NamesList().c_str());
  std::printf("dt: %.3f\n", dt->dt());
  // One TEB call through the installed planners library.
  mpteb::TebPlanner planner{mpteb::TebConfig()};
  mpteb::PlanRequest request;
  request.goal = {2.0, 0.0, 0.0};
  const mpteb::PlanResult plan = planner.Plan(request);
  std::printf("plan: %s\n", mpteb::ToString(plan.status));
  // The simulator's robot and a predictor link too.
  mpteb::sim::Robot robot{mpteb::sim::RobotOptions()};
  mpteb::ConstantVelocityPredictor predictor;
  std::printf("predictor: %s\n", predictor.Name().c_str());
  return result.usable() && dt->dt() < 0.11 &&
                 plan.status == mpteb::PlanStatus::kOk
             ? 0
             : 1;
}
