#include "terms/term_personal_space.h"

#include "gtest/gtest.h"
#include "tests/terms/term_test_util.h"

namespace mpteb {
namespace {

using testing::AddTerm;
using testing::Scene;
using testing::TestBand;
using testing::Walker;

TEST(PersonalSpaceTerm, OnPosesWithinThreeSigmaFront) {
  // Poses 1-4 at x = 0.4 .. 1.6; a person standing at x = 5.
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  const SocialScene scene = Scene({Walker(1, {5.0, 0.0}, {0, 0})});
  AddTerm("personal_space", "{}", scene, &band);  // 3 * 1.2 = 3.6 m
  EXPECT_EQ(band.Count("personal_space"), 1);     // x = 1.6, 3.4 m away
  AddTerm("personal_space", "{sigma_front: 1.5}", scene, &band);  // 4.5 m
  EXPECT_EQ(band.Count("personal_space"), 3);
  EXPECT_GT(band.SquaredError("personal_space"), 0.0);
}

TEST(PersonalSpaceTerm, WeightIsDeltaMpTimesItsOwn) {
  TestBand band({0, 0}, {2, 0}, 6, 0.0, 0.4);
  SocialScene scene = Scene({Walker(1, {2.0, 0.5}, {0, 0})});
  scene.delta_mp = 0.5;
  AddTerm("personal_space", "{weight: 4}", scene, &band);
  ASSERT_EQ(band.Count("personal_space"), 4);
  EXPECT_DOUBLE_EQ(band.graph.edges()[0]->weights()[0], 2.0);
  EXPECT_FALSE(MakeTerm(BuiltinTermRegistry(), "personal_space", YAML::Node())
                   ->KeepsClearOfPeople());
}

}  // namespace
}  // namespace mpteb
