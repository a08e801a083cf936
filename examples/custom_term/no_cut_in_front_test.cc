// The edge with mpteb's edge test kit (installed as mpteb::edge_test_kit),
// and the term on a band, read from YAML through a registry of its own.

#include "no_cut_in_front.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "framework/graph.h"
#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "planners/planner_factory.h"
#include "terms/builtin_terms.h"
#include "tests/edge_test_kit.h"

namespace no_cut {
namespace {

using mpteb::EdgeBase;
using mpteb::Graph;
using mpteb::VertexBase;
using mpteb::VertexHuman;
using mpteb::VertexPose;
namespace kit = mpteb::testing;

NoCutInFrontCost Zone(double heading) {
  NoCutInFrontCost cost;
  cost.heading = heading;
  cost.length = 1.5;
  cost.half_width = 0.5;
  return cost;
}

// [edge test]
TEST(EdgeNoCutInFront, ZeroOutsideTheZone) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.0, 0.0, 0.0);
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.0, 0.0, 1, 0.0);
  EdgeNoCutInFront edge(pose, person, Zone(0.0));  // walking along +x
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-0.3, 0.0), Eigen::Vector2d(1.8, 0.0),
        Eigen::Vector2d(0.7, 0.6), Eigen::Vector2d(0.7, -0.6)}) {
    pose->Set(p.x(), p.y(), 1.0);
    EXPECT_TRUE(kit::ErrorIsZero(edge)) << p.transpose();
  }
}

TEST(EdgeNoCutInFront, DepthInsideTheZone) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(0.3, 0.1, 0.0);
  VertexHuman* person = graph.AddVertex<VertexHuman>(0.0, 0.0, 1, 0.0);
  EdgeNoCutInFront along_x(pose, person, Zone(0.0));
  // a = 0.3, length - a = 1.2, half_width - |l| = 0.4: 0.3.
  EXPECT_TRUE(kit::ErrorNear(along_x, {0.3}, 1e-12));
  // Walking along +y from (1, 1); the robot at (1.2, 2): a = 1, l = -0.2,
  // length - a = 0.5, half_width - |l| = 0.3: 0.3.
  person->Set(1.0, 1.0, 1, 0.0);
  pose->Set(1.2, 2.0, 0.0);
  EdgeNoCutInFront along_y(pose, person, Zone(M_PI / 2));
  EXPECT_TRUE(kit::ErrorNear(along_y, {0.3}, 1e-12));
}

// Inside the zone and away from its kinks: the border (depth 0), where the
// nearest way out changes, and the person's line (l = 0).  Outside, the
// edge is 0 with a zero Jacobian (HingeSkipIsExact below).
bool InsideAwayFromKinks(const EdgeBase& edge) {
  const double* p = edge.vertex(0)->data();
  const double* h = edge.vertex(1)->data();
  const NoCutInFrontCost zone = Zone(0.7);
  const double dx = p[0] - h[0], dy = p[1] - h[1];
  const double a = std::cos(zone.heading) * dx + std::sin(zone.heading) * dy;
  const double l = -std::sin(zone.heading) * dx + std::cos(zone.heading) * dy;
  std::vector<double> ways = {a, zone.length - a,
                              zone.half_width - std::abs(l)};
  std::sort(ways.begin(), ways.end());
  constexpr double kMargin = 0.1;
  return ways[0] > kMargin && ways[1] - ways[0] > kMargin &&
         std::abs(l) > kMargin;
}

// The pose anywhere around the zone of a person walking at heading 0.7,
// inside it about a third of the time.
void AroundThePerson(const std::vector<VertexBase*>& v, std::mt19937* rng) {
  std::uniform_real_distribution<double> ahead(-0.3, 1.8), side(-0.7, 0.7);
  kit::SampleHuman(v[1], rng, 1.0);
  kit::SamplePose(v[0], rng, 1.0);
  const double a = ahead(*rng), l = side(*rng);
  const double c = std::cos(0.7), s = std::sin(0.7);
  v[0]->data()[0] = v[1]->data()[0] + c * a - s * l;
  v[0]->data()[1] = v[1]->data()[1] + s * a + c * l;
}

TEST(EdgeNoCutInFront, JacobianMatchesNumeric) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>();
  VertexHuman* person = graph.AddVertex<VertexHuman>();
  EdgeNoCutInFront edge(pose, person, Zone(0.7));
  EXPECT_TRUE(kit::JacobiansMatchNumericAtRandomPoints(
      edge, AroundThePerson, InsideAwayFromKinks, 100, 7));
  EXPECT_TRUE(kit::HingeSkipIsExact(edge, AroundThePerson, 200, 8));
}

TEST(EdgeNoCutInFront, FiniteAtDegenerateInputs) {
  Graph graph;
  VertexPose* pose = graph.AddVertex<VertexPose>(2.0, 3.0, 0.0);
  VertexHuman* person = graph.AddVertex<VertexHuman>(2.0, 3.0, 1, 0.0);
  EdgeNoCutInFront on_the_person(pose, person, Zone(0.0));
  EXPECT_TRUE(kit::ErrorAndJacobiansFinite(on_the_person));
  EXPECT_TRUE(kit::ErrorIsZero(on_the_person));
  NoCutInFrontCost empty = Zone(0.0);
  empty.length = 0.0;  // a standing person's zone
  EdgeNoCutInFront no_zone(pose, person, empty);
  EXPECT_TRUE(kit::ErrorAndJacobiansFinite(no_zone));
  EXPECT_TRUE(kit::ErrorIsZero(no_zone));
}
// [edge test]

// A band along +x and a person crossing it from the right, 1 m/s.
struct Crossing {
  Crossing() {
    for (int i = 0; i < 8; ++i) {
      poses.push_back(graph.AddVertex<VertexPose>(0.5 * i, 0.0, 0.0));
      if (i + 1 < 8) dts.push_back(graph.AddVertex<mpteb::VertexTimeDiff>(0.5));
    }
    static const mpteb::RobotFootprint disc =
        mpteb::RobotFootprint::Circular(0.2);
    scene.robot.footprint = &disc;
    mpteb::PredictedPerson p;
    p.id = 1;
    p.position = {2.0, -2.0};
    p.velocity = {0.0, 1.0};
    scene.people = {p};
  }
  int Count() const {
    int n = 0;
    for (const auto& e : graph.edges()) n += e->Name() == std::string(kName);
    return n;
  }
  static constexpr const char* kName = EdgeNoCutInFront::kName;
  Graph graph;
  std::vector<VertexPose*> poses;
  std::vector<mpteb::VertexTimeDiff*> dts;
  mpteb::SocialScene scene;
};

// [term test]
TEST(NoCutInFrontTerm, OnPosesAheadOfAWalkingPersonFromItsSection) {
  mpteb::TermRegistry registry;
  RegisterNoCutInFront(&registry);
  Crossing band;
  auto term = mpteb::MakeTerm(registry, "no_cut_in_front",
                              YAML::Load("{weight: 5, headway: 2}"));
  term->Prepare(band.scene);
  mpteb::AddSocialTermEdges(band.scene, {term.get()}, &band.graph, band.poses,
                            band.dts, 1.0);
  // The person walks up x = 2; the poses near it at 1.5-2.5 s are in the
  // zone of the 2 m they walk in 2 s.
  EXPECT_GT(band.Count(), 0);
  EXPECT_DOUBLE_EQ(band.graph.edges()[0]->weights()[0], 5.0);
  // A standing person has no zone.
  band.graph.ClearEdges();
  band.scene.people[0].velocity = {0.0, 0.0};
  term->Prepare(band.scene);
  mpteb::AddSocialTermEdges(band.scene, {term.get()}, &band.graph, band.poses,
                            band.dts, 1.0);
  EXPECT_EQ(band.Count(), 0);
}
// [term test]

// [ablation test]
// The terms MP-TEB would put in its bands, read from `yaml` through a
// registry with the built-in terms and this one.
std::vector<std::string> TermsOf(const std::string& yaml) {
  mpteb::TermRegistry registry;
  mpteb::RegisterBuiltinTerms(&registry);
  RegisterNoCutInFront(&registry);
  const mpteb::PlannerParams params =
      mpteb::ReadPlannerParams(YAML::Load(yaml), "params.yaml", registry);
  std::vector<std::string> names;
  for (const auto& term : params.mpteb.BuildTerms(&params.edges)) {
    names.push_back(term->Name());
  }
  return names;
}

TEST(NoCutInFrontTerm, SwitchedOnAndOffFromYaml) {
  const std::string terms =
      "terms: [human_like, predicted_human, priority_side, no_cut_in_front]";
  const std::vector<std::string> eq8 = {"human_like", "predicted_human",
                                        "priority_side"};
  std::vector<std::string> on = eq8;
  on.push_back("no_cut_in_front");
  EXPECT_EQ(TermsOf("mpteb: {" + terms + "}"), on);
  EXPECT_EQ(TermsOf("mpteb: {" + terms + ", no_cut_in_front: {weight: 5}}"),
            on);
  // Off in its own section, or by its edge type, or left out of the list.
  EXPECT_EQ(
      TermsOf("mpteb: {" + terms + ", no_cut_in_front: {enabled: false}}"),
      eq8);
  EXPECT_EQ(TermsOf("mpteb: {" + terms +
                    "}\nedges: {no_cut_in_front: {enabled: false}}"),
            eq8);
  EXPECT_EQ(TermsOf("{}"), eq8);
  // The built-in registry alone does not know the term.
  EXPECT_THROW(
      mpteb::ReadPlannerParams(YAML::Load("mpteb: {" + terms + "}"), "on.yaml"),
      mpteb::InputError);
}
// [ablation test]

TEST(NoCutInFrontTerm, ABadValueNamesTheFileTheKeyAndTheRange) {
  mpteb::TermRegistry registry;
  mpteb::RegisterBuiltinTerms(&registry);
  RegisterNoCutInFront(&registry);
  try {
    mpteb::ReadPlannerParams(
        YAML::Load("mpteb: {terms: [no_cut_in_front], no_cut_in_front: "
                   "{headway: -1}}"),
        "bad.yaml", registry);
    FAIL() << "no error";
  } catch (const mpteb::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("bad.yaml"), std::string::npos) << message;
    EXPECT_NE(message.find("mpteb.no_cut_in_front.headway"), std::string::npos)
        << message;
    EXPECT_NE(message.find("10"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace no_cut
