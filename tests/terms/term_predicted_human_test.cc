#include "terms/term_predicted_human.h"

#include "gtest/gtest.h"
#include "tests/terms/term_test_util.h"

namespace mpteb {
namespace {

using testing::AddTerm;
using testing::Scene;
using testing::TestBand;
using testing::Walker;

constexpr char kOff[] = "{constant_velocity_sample: {enabled: false}}";

TEST(PredictedHumanTerm, OneEdgePerPoseAndNearbySample) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  AddTerm("predicted_human", kOff, Scene({Walker(1, {2.0, 0.5}, {-0.5, 0.0})}),
          &band);
  EXPECT_EQ(band.Count("predicted_human"), 4);  // poses 1-4
  EXPECT_GT(band.SquaredError("predicted_human"), 0.0);
  // Far beyond inflation_distance + both radii + 1 m: nothing.
  AddTerm("predicted_human", kOff, Scene({Walker(1, {20.0, 0.5}, {0.0, 0.0})}),
          &band);
  EXPECT_EQ(band.Count("predicted_human"), 0);
  // Poses beyond the horizon get none.
  SocialScene near = Scene({Walker(1, {2.0, 0.5}, {-0.5, 0.0})});
  near.horizon = 0.9;
  AddTerm("predicted_human", kOff, near, &band);
  EXPECT_EQ(band.Count("predicted_human"), 2);  // at 0.4 and 0.8 s
}

TEST(PredictedHumanTerm, SampleSharesSumToOne) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  PredictedPerson one = Walker(1, {2.0, 0.3}, {-0.5, 0.0});
  AddTerm("predicted_human", kOff, Scene({one}), &band);
  const double cost = band.SquaredError("predicted_human");
  ASSERT_GT(cost, 0.0);
  // The same future twice, weighted 1:3: each edge carries its share, the
  // pair costs what the one sample did.
  PredictedPerson two = one;
  two.samples.push_back(one.samples[0]);
  two.weights = {0.25, 0.75};
  AddTerm("predicted_human", kOff, Scene({two}), &band);
  EXPECT_EQ(band.Count("predicted_human"), 8);
  EXPECT_NEAR(band.SquaredError("predicted_human"), cost, 1e-12);
  // samples_per_person 1: the first sample alone, at its full weight.
  SocialScene first = Scene({two});
  first.samples_per_person = 1;
  AddTerm("predicted_human", kOff, first, &band);
  EXPECT_EQ(band.Count("predicted_human"), 4);
  EXPECT_NEAR(band.SquaredError("predicted_human"), cost, 1e-12);
}

TEST(PredictedHumanTerm, ConstantVelocitySampleAddsOneMore) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  const SocialScene scene = Scene({Walker(1, {2.0, 0.5}, {-0.5, 0.0})});
  AddTerm("predicted_human", "{}", scene, &band);  // on, share 0.5
  EXPECT_EQ(band.Count("predicted_human"), 8);
  // A person without samples is already at constant velocity: no extra.
  PredictedPerson bare;
  bare.position = {2.0, 0.5};
  bare.velocity = {-0.5, 0.0};
  AddTerm("predicted_human", "{}", Scene({bare}), &band);
  EXPECT_EQ(band.Count("predicted_human"), 4);
}

TEST(PredictedHumanTerm, ClearanceWeightFollowsTheMultiplier) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  SocialScene scene = Scene({Walker(1, {2.0, 0.5}, {-0.5, 0.0})});
  scene.delta_mp = 2.0;
  auto term = MakeTerm(BuiltinTermRegistry(), "predicted_human",
                       YAML::Load("{weight: 10, weight_inflation: 0.5, "
                                  "constant_velocity_sample: {enabled: "
                                  "false}}"));
  term->Prepare(scene);
  AddSocialTermEdges(scene, {term.get()}, &band.graph, band.poses, band.dts,
                     4.0);
  ASSERT_GT(band.Count("predicted_human"), 0);
  EXPECT_DOUBLE_EQ(band.graph.edges()[0]->weights()[0], 2.0 * 10.0 * 4.0);
  EXPECT_DOUBLE_EQ(band.graph.edges()[0]->weights()[1], 2.0 * 0.5);
  EXPECT_TRUE(term->KeepsClearOfPeople());
}

TEST(PredictedHumanTerm, NoPersonEdgesWhenTheSceneSaysSo) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  SocialScene scene = Scene({Walker(1, {2.0, 0.5}, {-0.5, 0.0})});
  scene.people_in_edges = false;
  AddTerm("predicted_human", "{}", scene, &band);
  EXPECT_EQ(band.Count("predicted_human"), 0);
}

}  // namespace
}  // namespace mpteb
