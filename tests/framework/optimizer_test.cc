#include "framework/optimizer.h"

#include <cmath>

#include "edges/builtin_edges.h"
#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "edges/chain_scene.h"
#include "framework/edge_config.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

OptimizerOptions Converging() {
  OptimizerOptions options;
  options.max_iterations = 200;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  return options;
}

void ExpectStraightEvenlySpaced(const ChainScene& scene, double goal_x,
                                double tolerance) {
  const int n = static_cast<int>(scene.poses.size());
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(scene.poses[i]->x(), goal_x * i / (n - 1), tolerance) << i;
    EXPECT_NEAR(scene.poses[i]->y(), 0.0, tolerance) << i;
  }
}

TEST(Optimizer, ChainBecomesStraightAndEvenlySpaced) {
  ChainSceneOptions options;
  options.num_poses = 12;
  ChainScene scene;
  BuildChainScene(options, &scene);
  const OptimizerResult result = Optimizer(Converging()).Optimize(&scene.graph);
  ASSERT_TRUE(result.usable()) << result.message;
  EXPECT_LT(result.final_cost, result.initial_cost);
  ExpectStraightEvenlySpaced(scene, 10.0, 1e-5);
  // Time optimality drives every dT to its lower bound.
  for (const VertexTimeDiff* dt : scene.time_diffs) {
    EXPECT_NEAR(dt->dt(), options.min_dt, 1e-9);
  }
  // Start and goal are fixed.
  EXPECT_DOUBLE_EQ(scene.poses.front()->x(), 0.0);
  EXPECT_DOUBLE_EQ(scene.poses.back()->x(), 10.0);
}

TEST(Optimizer, DoglegReachesTheSameAnswer) {
  ChainSceneOptions options;
  options.num_poses = 8;
  ChainScene scene;
  BuildChainScene(options, &scene);
  OptimizerOptions solver = Converging();
  solver.strategy = OptimizerOptions::Strategy::kDogleg;
  const OptimizerResult result = Optimizer(solver).Optimize(&scene.graph);
  ASSERT_TRUE(result.usable()) << result.message;
  EXPECT_EQ(result.summary.trust_region_strategy_type, ceres::DOGLEG);
  ExpectStraightEvenlySpaced(scene, 10.0, 1e-5);
}

TEST(Optimizer, CostPerEdgeTypeAddsUpToTheFinalCost) {
  ChainSceneOptions options;
  options.num_poses = 10;
  options.weight_time = 3.0;
  ChainScene scene;
  BuildChainScene(options, &scene);
  OptimizerOptions solver;
  solver.max_iterations = 3;
  const OptimizerResult result = Optimizer(solver).Optimize(&scene.graph);
  ASSERT_EQ(result.cost_per_edge_type.size(), 2u);
  const EdgeTypeCost& time = result.cost_per_edge_type.at("time_optimal");
  const EdgeTypeCost& path = result.cost_per_edge_type.at("shortest_path");
  EXPECT_EQ(time.count, 9);
  EXPECT_EQ(path.count, 9);
  EXPECT_NEAR(time.cost + path.cost, result.final_cost, 1e-9);
  // Each edge's own Cost() agrees with what the solver reported.
  double time_sum = 0.0;
  for (const auto& edge : scene.graph.edges()) {
    if (std::string(edge->Name()) == "time_optimal") time_sum += edge->Cost();
  }
  EXPECT_NEAR(time_sum, time.cost, 1e-12);
  // 1/2 * w * dT^2 per edge.
  double expected = 0.0;
  for (const VertexTimeDiff* dt : scene.time_diffs) {
    expected += 0.5 * 3.0 * dt->dt() * dt->dt();
  }
  EXPECT_NEAR(time.cost, expected, 1e-12);
}

TEST(Optimizer, EdgeConfigSwitchesOffAndScales) {
  ChainSceneOptions options;
  options.num_poses = 6;
  ChainScene scene;
  BuildChainScene(options, &scene);
  EdgeConfig config;
  config.Set("shortest_path", {/*enabled=*/false, 1.0});
  config.Set("time_optimal", {/*enabled=*/true, 4.0});
  const double y_before = scene.poses[2]->y();
  OptimizerOptions solver;
  solver.max_iterations = 1;
  const OptimizerResult result =
      Optimizer(solver).Optimize(&scene.graph, &config);
  ASSERT_TRUE(result.usable());
  EXPECT_EQ(result.cost_per_edge_type.count("shortest_path"), 0u);
  // With the path term off nothing moves the poses.
  EXPECT_DOUBLE_EQ(scene.poses[2]->y(), y_before);
  // The scale multiplies the weight: cost = 1/2 * 4 * sum dT^2.
  double expected_initial = 0.0;
  for (int i = 0; i < 5; ++i) expected_initial += 0.5 * 4.0 * 0.3 * 0.3;
  EXPECT_NEAR(result.initial_cost, expected_initial, 1e-12);
}

TEST(Optimizer, NoEnabledEdgesIsNotAnError) {
  Graph graph;
  graph.AddVertex<VertexPose>(0, 0, 0);
  const OptimizerResult result = Optimizer().Optimize(&graph);
  EXPECT_TRUE(result.usable());
  EXPECT_EQ(result.final_cost, 0.0);
}

TEST(Optimizer, RobustLossChangesTheCost) {
  Graph graph;
  VertexTimeDiff* dt = graph.AddVertex<VertexTimeDiff>(2.0);
  dt->set_fixed(true);
  EdgeTimeOptimal* edge = graph.AddEdge<EdgeTimeOptimal>(dt);
  EXPECT_DOUBLE_EQ(edge->Cost(), 0.5 * 4.0);
  edge->set_loss({RobustLoss::Type::kHuber, 1.0});
  // Huber with a = 1 at s = 4: 2 * sqrt(s) - 1 = 3, halved.
  EXPECT_DOUBLE_EQ(edge->Cost(), 1.5);
  const OptimizerResult result = Optimizer().Optimize(&graph);
  EXPECT_NEAR(result.cost_per_edge_type.at("time_optimal").cost, 1.5, 1e-12);
}

}  // namespace
}  // namespace mpteb
