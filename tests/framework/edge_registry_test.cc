#include "framework/edge_registry.h"

#include <random>

#include "edges/builtin_edges.h"
#include "edges/edge_time_optimal.h"
#include "framework/graph.h"
#include "gtest/gtest.h"
#include "tests/edge_test_kit.h"
#include "vertices/vertex_factory.h"

namespace mpteb {
namespace {

TEST(EdgeRegistry, RegistersBuiltinsExplicitly) {
  EdgeRegistry registry;
  EXPECT_TRUE(registry.Names().empty());  // nothing registers itself
  RegisterBuiltinEdges(&registry);
  EXPECT_TRUE(registry.Contains("time_optimal"));
  EXPECT_TRUE(registry.Contains("shortest_path"));
  EXPECT_EQ(registry.Find("bogus"), nullptr);
  EXPECT_EQ(registry.Names(), BuiltinEdgeRegistry().Names());
}

TEST(EdgeRegistry, DuplicateAndUnknownNamesAreProgrammerErrors) {
  EdgeRegistry registry;
  RegisterBuiltinEdges(&registry);
  EXPECT_DEATH(RegisterBuiltinEdges(&registry), "registered twice");
  EXPECT_DEATH(registry.Get("bogus"), "unknown edge type 'bogus'");
}

TEST(EdgeRegistry, CreateChecksVertexTypes) {
  Graph graph;
  VertexBase* pose = graph.AddVertex(CreateVertex("pose"));
  EXPECT_DEATH(BuiltinEdgeRegistry().Create("time_optimal", {pose}),
               "vertex 0");
}

// Walks every registered edge type: a registry round trip (name, group,
// vertices), block sizes that match the vertices, finite values at random
// points, weights applied outside the functor, and hand-written Jacobians
// equal to autodiff's.
class EveryRegisteredEdge : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRegisteredEdge, IsConsistentWithItsRegistration) {
  const EdgeRegistry& registry = BuiltinEdgeRegistry();
  const EdgeTypeInfo& info = registry.Get(GetParam());
  Graph graph;
  std::vector<VertexBase*> vertices;
  for (const std::string& type : info.vertex_types) {
    vertices.push_back(graph.AddVertex(CreateVertex(type)));
  }
  std::unique_ptr<EdgeBase> edge = registry.Create(info.name, vertices);
  EXPECT_EQ(edge->Name(), info.name);
  EXPECT_EQ(edge->Group(), info.group);
  EXPECT_FALSE(info.description.empty());
  EXPECT_GT(edge->NumResiduals(), 0);

  const std::vector<int> sizes = edge->ParameterBlockSizes();
  ASSERT_EQ(sizes.size(), vertices.size());
  for (size_t i = 0; i < sizes.size(); ++i) {
    EXPECT_EQ(sizes[i], vertices[i]->Dimension()) << "vertex " << i;
  }
  const std::unique_ptr<ceres::CostFunction> cost = edge->MakeCostFunction();
  EXPECT_EQ(cost->num_residuals(), edge->NumResiduals());
  EXPECT_EQ(cost->parameter_block_sizes(),
            std::vector<int32_t>(sizes.begin(), sizes.end()));

  std::mt19937 rng(42);
  for (int trial = 0; trial < 50; ++trial) {
    testing::SampleAll(vertices, &rng);
    ASSERT_TRUE(testing::ErrorAndJacobiansFinite(*edge));
    // Weight w scales the cost by w: the functor itself is unweighted.
    edge->SetWeight(1.0);
    const double unit = edge->Cost();
    edge->SetWeight(3.0);
    EXPECT_NEAR(edge->Cost(), 3.0 * unit, 1e-9 * (1.0 + unit));
    // Hand-written Jacobians (kAnalyticJacobian) must be autodiff's exactly,
    // weighted as the solver weights them.
    if (edge->HasAnalyticJacobian()) {
      ASSERT_TRUE(testing::AnalyticJacobianEqualsAutodiff(*edge));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryRegisteredEdge,
                         ::testing::ValuesIn(BuiltinEdgeRegistry().Names()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param;
                         });

}  // namespace
}  // namespace mpteb
