#include "framework/sparse_lm.h"

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ceres/manifold.h"
#include "edges/edge_acceleration.h"
#include "edges/edge_kinematics_diff_drive.h"
#include "edges/edge_shortest_path.h"
#include "edges/edge_time_optimal.h"
#include "edges/edge_velocity.h"
#include "edges/edge_via_point.h"
#include "edges/chain_scene.h"
#include "framework/edge.h"
#include "framework/edge_config.h"
#include "framework/graph.h"
#include "framework/optimizer.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using Backend = OptimizerOptions::Backend;

// A 3-vector whose last coordinate the manifold holds (tangent size 2, a
// PlusJacobian that is not the identity).
class VertexPlanar : public Vertex<3> {
 public:
  VertexPlanar(double a, double b, double c) { estimate_ = {a, b, c}; }
  const char* TypeName() const override { return "planar"; }
  ceres::Manifold* manifold() const override {
    static ceres::SubsetManifold* manifold = new ceres::SubsetManifold(3, {2});
    return manifold;
  }
};

class VertexScalar : public Vertex<1> {
 public:
  explicit VertexScalar(double x) { estimate_ = {x}; }
  const char* TypeName() const override { return "scalar"; }
};

// r_i = x_i^2 / 2 + x_i - t_i: non-linear, so LM needs several steps.
struct PullCost {
  double target[3];
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = 0.5 * x[i] * x[i] + x[i] - target[i];
    return true;
  }
};
class EdgePull : public Edge<PullCost, 3, VertexPlanar> {
 public:
  EdgePull(VertexPlanar* v, double t0, double t1, double t2)
      : Edge(PullCost{{t0, t1, t2}}, v) {}
  const char* Name() const override { return "test_pull"; }
  const char* Group() const override { return "test"; }
};

struct SpringCost {
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    r[0] = a[0] - b[0] - 1.0;
    r[1] = a[1] - b[1];
    r[2] = a[2] * b[2] - 0.5 + a[0] * b[1];
    return true;
  }
};
class EdgeSpring : public Edge<SpringCost, 3, VertexPlanar, VertexPlanar> {
 public:
  EdgeSpring(VertexPlanar* a, VertexPlanar* b) : Edge(SpringCost(), a, b) {}
  const char* Name() const override { return "test_spring"; }
  const char* Group() const override { return "test"; }
};

// r = x - 5, but the functor fails above 3: LM's full step is invalid and
// must be retried with a smaller trust region.
struct GuardedCost {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    if (x[0] > T(3.0)) return false;
    r[0] = x[0] - 5.0;
    return true;
  }
};
class EdgeGuarded : public Edge<GuardedCost, 1, VertexScalar> {
 public:
  explicit EdgeGuarded(VertexScalar* v) : Edge(GuardedCost(), v) {}
  const char* Name() const override { return "test_guarded"; }
  const char* Group() const override { return "test"; }
};

// Every vertex value of a graph, in vertex order.
std::vector<double> Values(const Graph& graph) {
  std::vector<double> values;
  for (const auto& v : graph.vertices()) {
    values.insert(values.end(), v->data(), v->data() + v->Dimension());
  }
  return values;
}

struct Solved {
  OptimizerResult result;
  std::vector<double> values;
};

Solved SolveWith(Backend backend, OptimizerOptions options,
                 const std::function<void(Graph*)>& build,
                 const EdgeConfig* config = nullptr) {
  Graph graph;
  build(&graph);
  options.backend = backend;
  Solved solved;
  solved.result = Optimizer(options).Optimize(&graph, config);
  solved.values = Values(graph);
  return solved;
}

// The sparse LM loop must take Ceres' steps: same values, cost and step
// counts after the same number of iterations.
void ExpectSameAsCeres(const OptimizerOptions& options,
                       const std::function<void(Graph*)>& build,
                       double tolerance = 1e-8) {
  const Solved ceres = SolveWith(Backend::kCeres, options, build);
  const Solved ours = SolveWith(Backend::kSparseLm, options, build);
  ASSERT_TRUE(ceres.result.usable()) << ceres.result.message;
  ASSERT_TRUE(ours.result.usable()) << ours.result.message;
  ASSERT_EQ(ceres.values.size(), ours.values.size());
  for (size_t i = 0; i < ours.values.size(); ++i) {
    EXPECT_NEAR(ours.values[i], ceres.values[i],
                tolerance * (1.0 + std::abs(ceres.values[i])))
        << "coordinate " << i;
  }
  EXPECT_NEAR(ours.result.initial_cost, ceres.result.initial_cost,
              1e-12 * (1.0 + ceres.result.initial_cost));
  EXPECT_NEAR(ours.result.final_cost, ceres.result.final_cost,
              tolerance * (1.0 + ceres.result.final_cost));
  EXPECT_EQ(ours.result.summary.num_successful_steps,
            ceres.result.summary.num_successful_steps);
  EXPECT_EQ(ours.result.summary.num_unsuccessful_steps,
            ceres.result.summary.num_unsuccessful_steps);
  EXPECT_EQ(ours.result.status, ceres.result.status)
      << "ours: " << ours.result.message << "; ceres: " << ceres.result.message;
}

void BuildChain(Graph* graph, int num_poses, bool robust) {
  // Mirrors BuildChainScene's zig-zag chain, in a caller-owned graph.
  std::vector<VertexPose*> poses;
  for (int i = 0; i < num_poses; ++i) {
    const double y =
        (i == 0 || i == num_poses - 1) ? 0.0 : (i % 2 ? 0.5 : -0.5);
    poses.push_back(
        graph->AddVertex<VertexPose>(10.0 * i / (num_poses - 1), y, 0.1 * i));
  }
  poses.front()->set_fixed(true);
  poses.back()->set_fixed(true);
  for (int i = 0; i + 1 < num_poses; ++i) {
    VertexTimeDiff* dt = graph->AddVertex<VertexTimeDiff>(0.3, 0.05);
    graph->AddEdge<EdgeTimeOptimal>(dt)->SetWeight(2.0);
    EdgeShortestPath* path =
        graph->AddEdge<EdgeShortestPath>(poses[i], poses[i + 1]);
    if (robust) path->set_loss({RobustLoss::Type::kCauchy, 0.5});
  }
}

void BuildPlanar(Graph* graph) {
  VertexPlanar* a = graph->AddVertex<VertexPlanar>(0.3, -0.2, 0.7);
  VertexPlanar* b = graph->AddVertex<VertexPlanar>(-1.0, 0.4, 1.5);
  VertexPlanar* c = graph->AddVertex<VertexPlanar>(2.0, 2.0, -0.5);
  c->set_fixed(true);
  graph->AddEdge<EdgePull>(a, 1.0, 2.0, 3.0);
  graph->AddEdge<EdgePull>(b, -0.2, 0.5, 0.0)->SetWeights({1.0, 4.0, 0.5});
  graph->AddEdge<EdgeSpring>(a, b);
  graph->AddEdge<EdgeSpring>(b, c);
}

// A TEB band's terms (velocity, acceleration, kinematics, time) on a
// zig-zag start: the acceleration terms span pose, dT, pose, dT, pose, so
// the band's half-bandwidth is 10, the solver's specialised case.
void BuildKinematicChain(Graph* graph) {
  const int num_poses = 16;
  std::vector<VertexPose*> poses;
  std::vector<VertexTimeDiff*> dts;
  for (int i = 0; i < num_poses; ++i) {
    const double y =
        (i == 0 || i == num_poses - 1) ? 0.0 : (i % 2 ? 0.15 : -0.15);
    poses.push_back(graph->AddVertex<VertexPose>(0.25 * i, y, 0.05 * i));
  }
  poses.front()->set_fixed(true);
  poses.back()->set_fixed(true);
  for (int i = 0; i + 1 < num_poses; ++i) {
    dts.push_back(graph->AddVertex<VertexTimeDiff>(0.4, 0.05));
    graph->AddEdge<EdgeTimeOptimal>(dts.back())->SetWeight(1.0);
    graph
        ->AddEdge<EdgeVelocity>(poses[i], poses[i + 1], dts[i],
                                VelocityLimits())
        ->SetWeights({2.0, 2.0});
    graph->AddEdge<EdgeKinematicsDiffDrive>(poses[i], poses[i + 1])
        ->SetWeights({100.0, 1.0});
  }
  for (int i = 0; i + 2 < num_poses; ++i) {
    graph
        ->AddEdge<EdgeAcceleration>(poses[i], poses[i + 1], poses[i + 2],
                                    dts[i], dts[i + 1], AccelerationLimits())
        ->SetWeights({1.0, 1.0});
  }
}

// A hub linked to every leaf: after any ordering the hub's row spans the
// matrix, so the band is too wide and the sparse LDL^T solves it.
void BuildStar(Graph* graph, int leaves = 40) {
  VertexPlanar* hub = graph->AddVertex<VertexPlanar>(0.1, 0.2, 0.3);
  for (int i = 0; i < leaves; ++i) {
    VertexPlanar* leaf =
        graph->AddVertex<VertexPlanar>(0.05 * i, -0.03 * i, 0.5);
    graph->AddEdge<EdgePull>(leaf, 0.1 * i, 1.0, 0.0);
    graph->AddEdge<EdgeSpring>(leaf, hub);
  }
}

OptimizerOptions Iterations(int n) {
  OptimizerOptions options;
  options.max_iterations = n;
  options.initial_trust_region_radius = 1.0;
  return options;
}

TEST(SparseLm, TakesCeresStepsOnAChain) {
  for (int iterations : {1, 2, 5, 50}) {
    SCOPED_TRACE(iterations);
    ExpectSameAsCeres(Iterations(iterations),
                      [](Graph* g) { BuildChain(g, 12, false); });
  }
}

TEST(SparseLm, TakesCeresStepsWithARobustLoss) {
  for (int iterations : {3, 40}) {
    SCOPED_TRACE(iterations);
    ExpectSameAsCeres(Iterations(iterations),
                      [](Graph* g) { BuildChain(g, 9, true); });
  }
}

TEST(SparseLm, TakesCeresStepsOnASubsetManifold) {
  for (int iterations : {1, 4, 30}) {
    SCOPED_TRACE(iterations);
    ExpectSameAsCeres(Iterations(iterations), BuildPlanar);
  }
  // The held coordinate did not move.
  const Solved ours =
      SolveWith(Backend::kSparseLm, Iterations(30), BuildPlanar);
  EXPECT_DOUBLE_EQ(ours.values[2], 0.7);
  EXPECT_DOUBLE_EQ(ours.values[5], 1.5);
  // The fixed vertex did not move.
  EXPECT_DOUBLE_EQ(ours.values[6], 2.0);
  EXPECT_DOUBLE_EQ(ours.values[7], 2.0);
}

TEST(SparseLm, BandedAndSparseFactorisationsBothTakeCeresSteps) {
  const Solved chain = SolveWith(Backend::kSparseLm, Iterations(3),
                                 [](Graph* g) { BuildChain(g, 30, false); });
  EXPECT_EQ(chain.result.linear_solver, "banded_cholesky");
  const Solved star = SolveWith(Backend::kSparseLm, Iterations(3),
                                [](Graph* g) { BuildStar(g); });
  EXPECT_EQ(star.result.linear_solver, "sparse_ldlt");
  for (int iterations : {1, 3, 20}) {
    SCOPED_TRACE(iterations);
    ExpectSameAsCeres(Iterations(iterations), [](Graph* g) { BuildStar(g); });
  }
  const Solved ceres =
      SolveWith(Backend::kCeres, Iterations(1), [](Graph* g) { BuildStar(g); });
  EXPECT_EQ(ceres.result.linear_solver, "ceres");
  const Solved band =
      SolveWith(Backend::kSparseLm, Iterations(1), BuildKinematicChain);
  EXPECT_EQ(band.result.linear_solver, "banded_cholesky");
  for (int iterations : {1, 2, 5}) {
    SCOPED_TRACE(iterations);
    ExpectSameAsCeres(Iterations(iterations), BuildKinematicChain, 1e-7);
  }
}

TEST(SparseLm, RetriesAStepThatCannotBeEvaluated) {
  auto build = [](Graph* g) {
    g->AddEdge<EdgeGuarded>(g->AddVertex<VertexScalar>(0.0));
  };
  OptimizerOptions options = Iterations(20);
  options.initial_trust_region_radius = 1e4;  // a full Gauss-Newton step
  const Solved ours = SolveWith(Backend::kSparseLm, options, build);
  ASSERT_TRUE(ours.result.usable()) << ours.result.message;
  EXPECT_GT(ours.result.summary.num_unsuccessful_steps, 0);
  EXPECT_LE(ours.values[0], 3.0);
  EXPECT_GT(ours.values[0], 2.5);  // it still made progress towards 5
  ExpectSameAsCeres(options, build);
}

TEST(SparseLm, ConvergesToTheChainsOptimum) {
  OptimizerOptions options;
  options.backend = Backend::kSparseLm;
  options.max_iterations = 200;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  ChainSceneOptions chain;
  chain.num_poses = 12;
  ChainScene scene;
  BuildChainScene(chain, &scene);
  const OptimizerResult result = Optimizer(options).Optimize(&scene.graph);
  ASSERT_TRUE(result.usable()) << result.message;
  EXPECT_EQ(result.status, OptimizerStatus::kConverged);
  const int n = static_cast<int>(scene.poses.size());
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(scene.poses[i]->x(), 10.0 * i / (n - 1), 1e-5) << i;
    EXPECT_NEAR(scene.poses[i]->y(), 0.0, 1e-5) << i;
  }
  for (const VertexTimeDiff* dt : scene.time_diffs) {
    EXPECT_NEAR(dt->dt(), chain.min_dt, 1e-9);
  }
}

TEST(SparseLm, CostPerEdgeTypeAndEdgeConfigAsCeres) {
  EdgeConfig config;
  config.Set("time_optimal", {/*enabled=*/true, 3.0});
  config.Set("shortest_path", {/*enabled=*/true, 0.5});
  auto build = [](Graph* g) { BuildChain(g, 10, false); };
  const Solved ceres =
      SolveWith(Backend::kCeres, Iterations(3), build, &config);
  const Solved ours =
      SolveWith(Backend::kSparseLm, Iterations(3), build, &config);
  ASSERT_EQ(ours.result.cost_per_edge_type.size(), 2u);
  double sum = 0.0;
  for (const auto& [name, entry] : ours.result.cost_per_edge_type) {
    const EdgeTypeCost& theirs = ceres.result.cost_per_edge_type.at(name);
    EXPECT_EQ(entry.count, theirs.count) << name;
    EXPECT_NEAR(entry.cost, theirs.cost, 1e-8 * (1.0 + theirs.cost)) << name;
    sum += entry.cost;
  }
  EXPECT_NEAR(sum, ours.result.final_cost, 1e-9);

  // A disabled edge type is left out, as in Ceres.
  config.Set("shortest_path", {/*enabled=*/false, 1.0});
  const Solved off =
      SolveWith(Backend::kSparseLm, Iterations(3), build, &config);
  EXPECT_EQ(off.result.cost_per_edge_type.count("shortest_path"), 0u);
}

TEST(SparseLm, ASolveAfterOthersGivesAFreshSolvesNumbers) {
  // SolveSparseLm reuses one solver per thread: whatever it solved before
  // (larger, smaller, sparse, with a manifold, failed) must not show.
  auto chain = [](Graph* g) { BuildChain(g, 14, true); };
  auto star = [](Graph* g) { BuildStar(g, 25); };
  Solved fresh;
  Solved fresh_star;
  std::thread first(
      [&] { fresh = SolveWith(Backend::kSparseLm, Iterations(6), chain); });
  first.join();
  std::thread second(
      [&] { fresh_star = SolveWith(Backend::kSparseLm, Iterations(6), star); });
  second.join();
  ASSERT_TRUE(fresh.result.usable());
  ASSERT_TRUE(fresh_star.result.usable());
  SolveWith(Backend::kSparseLm, Iterations(4),
            [](Graph* g) { BuildChain(g, 60, false); });
  SolveWith(Backend::kSparseLm, Iterations(4), [](Graph* g) { BuildStar(g); });
  const Solved again_star = SolveWith(Backend::kSparseLm, Iterations(6), star);
  EXPECT_EQ(again_star.result.linear_solver, "sparse_ldlt");
  EXPECT_EQ(again_star.values, fresh_star.values);
  EXPECT_EQ(again_star.result.final_cost, fresh_star.result.final_cost);
  SolveWith(Backend::kSparseLm, Iterations(4), BuildPlanar);
  SolveWith(Backend::kSparseLm, Iterations(4), [](Graph* g) {
    g->AddEdge<EdgeGuarded>(g->AddVertex<VertexScalar>(0.0));
  });
  SolveWith(Backend::kSparseLm, Iterations(4),
            [](Graph* g) { BuildChain(g, 5, false); });
  const Solved again = SolveWith(Backend::kSparseLm, Iterations(6), chain);
  ASSERT_EQ(again.values.size(), fresh.values.size());
  for (size_t i = 0; i < again.values.size(); ++i) {
    EXPECT_EQ(again.values[i], fresh.values[i]) << "coordinate " << i;
  }
  EXPECT_EQ(again.result.final_cost, fresh.result.final_cost);
  EXPECT_EQ(again.result.summary.num_successful_steps,
            fresh.result.summary.num_successful_steps);
  EXPECT_EQ(again.result.cost_per_edge_type.size(),
            fresh.result.cost_per_edge_type.size());
  for (const auto& [name, entry] : fresh.result.cost_per_edge_type) {
    EXPECT_EQ(again.result.cost_per_edge_type.at(name).cost, entry.cost);
    EXPECT_EQ(again.result.cost_per_edge_type.at(name).count, entry.count);
  }
}

TEST(SparseLm, ReusesTheStructureOfAnEarlierSolve) {
  // A solve reuses the ordering and J^T J pattern of the solve before on its
  // thread when its blocks and its terms on two or more free blocks are
  // that one's, whatever its terms on one block (MP-TEB's and the
  // obstacles', which follow the association), and otherwise those of an
  // earlier banded solve with the same blocks and block adjacency.  Its
  // numbers must be a fresh solver's every time, and a graph with the same
  // counts but another adjacency (one edge between poses 2 and 9 instead of
  // 4 and 5) or another vertex fixed must not reuse it.
  enum Extra { kNear, kSwapped, kFar };
  // BuildKinematicChain shifted sideways, plus one more kinematics edge
  // (on poses 4 and 5, 5 and 4, or 2 and 9), optionally with pose 3 fixed,
  // and `pulls` via-point terms on poses 6, 7, ... before it.
  auto band = [](double shift, Extra extra, bool fixed, int pulls = 0) {
    return [=](Graph* g) {
      BuildKinematicChain(g);
      std::vector<VertexPose*> poses;
      for (const auto& v : g->vertices()) {
        if (auto* pose = dynamic_cast<VertexPose*>(v.get())) {
          pose->data()[1] += shift;
          poses.push_back(pose);
        }
      }
      if (fixed) poses[3]->set_fixed(true);
      for (int i = 0; i < pulls; ++i) {
        g->AddEdge<EdgeViaPoint>(poses[6 + i],
                                 Eigen::Vector2d(0.25 * (6 + i), 0.3))
            ->SetWeight(2.0);
      }
      const int a = extra == kNear ? 4 : extra == kSwapped ? 5 : 2;
      const int b = extra == kNear ? 5 : extra == kSwapped ? 4 : 9;
      g->AddEdge<EdgeKinematicsDiffDrive>(poses[a], poses[b])
          ->SetWeights({100.0, 1.0});
    };
  };
  auto star = [](double shift) {
    return [=](Graph* g) {
      BuildStar(g, 25);
      for (const auto& v : g->vertices()) v->data()[0] += shift;
    };
  };
  struct Step {
    std::function<void(Graph*)> build;
    bool reused;
  };
  const std::vector<Step> steps = {
      {band(0.0, kNear, false), false},
      {band(0.05, kNear, false), true},     // the solve before's
      {band(0.05, kSwapped, false), true},  // the same adjacency
      {band(0.1, kFar, false), false},
      {band(-0.05, kNear, false), true},  // kept from two solves before
      {band(-0.05, kNear, false, 2), true},
      {band(0.0, kNear, false, 1), true},
      {band(0.0, kNear, true), false},
      {star(0.0), false},  // sparse
      {star(0.3), true},
      {band(0.1, kFar, false), true},  // kept from seven solves before
      {band(0.0, kNear, true), true},
  };
  // The sequence on a thread of its own, whose solver has seen nothing
  // else; each fresh solve on another new thread.
  std::thread sequence([&] {
    for (size_t i = 0; i < steps.size(); ++i) {
      Solved fresh;
      std::thread own([&] {
        fresh = SolveWith(Backend::kSparseLm, Iterations(6), steps[i].build);
      });
      own.join();
      const Solved solved =
          SolveWith(Backend::kSparseLm, Iterations(6), steps[i].build);
      ASSERT_TRUE(solved.result.usable()) << "step " << i;
      EXPECT_FALSE(fresh.result.structure_reused) << "step " << i;
      EXPECT_EQ(solved.result.structure_reused, steps[i].reused)
          << "step " << i;
      EXPECT_EQ(solved.result.linear_solver, fresh.result.linear_solver);
      EXPECT_EQ(solved.values, fresh.values) << "step " << i;
      EXPECT_EQ(solved.result.final_cost, fresh.result.final_cost)
          << "step " << i;
      EXPECT_EQ(solved.result.summary.num_successful_steps,
                fresh.result.summary.num_successful_steps)
          << "step " << i;
    }
  });
  sequence.join();
}

// OptimizerOptions::band_cache_size: how many banded structures a thread
// keeps.  A, B, A reuses A's ordering on the third solve only when the
// cache holds two; the numbers are the same either way.
TEST(SparseLm, BandCacheSizeBoundsWhatIsKept) {
  auto a = [](Graph* g) { BuildKinematicChain(g); };
  auto b = [](Graph* g) { BuildChain(g, 12, false); };
  for (int size : {0, 1, 2, 8}) {
    OptimizerOptions options = Iterations(4);
    options.band_cache_size = size;
    std::vector<Solved> solved;
    std::thread sequence([&] {
      for (const auto& build :
           {std::function<void(Graph*)>(a), std::function<void(Graph*)>(b),
            std::function<void(Graph*)>(a)}) {
        solved.push_back(SolveWith(Backend::kSparseLm, options, build));
      }
    });
    sequence.join();
    ASSERT_EQ(solved.size(), 3u);
    EXPECT_FALSE(solved[1].result.structure_reused) << size;
    EXPECT_EQ(solved[2].result.structure_reused, size >= 2) << size;
    EXPECT_EQ(solved[2].values, solved[0].values) << size;
    EXPECT_EQ(solved[2].result.final_cost, solved[0].result.final_cost);
  }
}

TEST(SparseLm, GraphsWithoutWorkAreNotErrors) {
  // No edges.
  const Solved empty = SolveWith(Backend::kSparseLm, Iterations(5),
                                 [](Graph* g) { g->AddVertex<VertexPose>(); });
  EXPECT_EQ(empty.result.status, OptimizerStatus::kConverged);
  EXPECT_EQ(empty.result.final_cost, 0.0);
  // Only fixed vertices: the cost is reported, nothing moves.
  const Solved fixed =
      SolveWith(Backend::kSparseLm, Iterations(5), [](Graph* g) {
        VertexTimeDiff* dt = g->AddVertex<VertexTimeDiff>(2.0);
        dt->set_fixed(true);
        g->AddEdge<EdgeTimeOptimal>(dt);
      });
  EXPECT_TRUE(fixed.result.usable());
  EXPECT_DOUBLE_EQ(fixed.result.final_cost, 0.5 * 4.0);
  EXPECT_DOUBLE_EQ(fixed.values[0], 2.0);
}

TEST(SparseLm, BoundsAndDoglegRunInCeres) {
  // Ceres handles bounds with a projected line search; a graph with
  // bounded free vertices is therefore solved by Ceres whatever the
  // backend, and gives Ceres' numbers exactly.
  auto build = [](Graph* g) {
    BuildChain(g, 8, false);
    for (const auto& v : g->vertices()) {
      if (v->Dimension() == 3 && !v->fixed()) v->SetLowerBound(1, 0.2);
    }
  };
  const Solved ceres = SolveWith(Backend::kCeres, Iterations(4), build);
  const Solved ours = SolveWith(Backend::kSparseLm, Iterations(4), build);
  EXPECT_EQ(ours.values, ceres.values);
  for (int pose = 1; pose < 7; ++pose) {  // the free poses' y
    EXPECT_GE(ours.values[3 * pose + 1], 0.2 - 1e-12) << pose;
  }
  OptimizerOptions dogleg = Iterations(4);
  dogleg.strategy = OptimizerOptions::Strategy::kDogleg;
  const Solved d = SolveWith(Backend::kSparseLm, dogleg,
                             [](Graph* g) { BuildChain(g, 8, false); });
  EXPECT_EQ(d.result.summary.trust_region_strategy_type, ceres::DOGLEG);
}

}  // namespace
}  // namespace mpteb
