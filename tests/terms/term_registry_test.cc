#include "terms/term_registry.h"

#include <string>

#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "terms/builtin_terms.h"
#include "tests/terms/term_test_util.h"

namespace mpteb {
namespace {

using testing::Scene;
using testing::TestBand;
using testing::Walker;

// A term of the test's own: one edge-free call record per pose and person,
// to see the order the driver calls the terms in.
class RecordingTerm final : public SocialTerm {
 public:
  static constexpr char kName[] = "recording";
  static constexpr char kHelp[] = "records its calls";
  static constexpr const char* kEdgeType = "";
  struct Params {
    double tag = 1.0;
  };
  static const OptionTable<Params>& Options() {
    static const auto* const table =
        &(*new OptionTable<Params>())
             .Double("tag", &Params::tag, "", 0.0, 10.0, "written to the log");
    return *table;
  }
  explicit RecordingTerm(const Params& params) : params_(params) {}
  const char* Name() const override { return kName; }
  void AddForPose(const SocialScene&, const TermPose& pose,
                  TermGraph*) const override {
    log_ += "p" + std::to_string(pose.index) + "@" +
            std::to_string(static_cast<int>(params_.tag)) + " ";
  }
  void AddForPerson(const SocialScene&, const TermPose& pose,
                    TermPerson* person, TermGraph*) const override {
    log_ += "h" + std::to_string(pose.index) + "." +
            std::to_string(person->index()) + " ";
  }
  const std::string& log() const { return log_; }

 private:
  Params params_;
  mutable std::string log_;  // single-threaded in this test
};

TEST(TermRegistry, HoldsTheBuiltinTerms) {
  const TermRegistry& registry = BuiltinTermRegistry();
  EXPECT_EQ(registry.NamesList(),
            "human_like, personal_space, predicted_human, priority_side");
  EXPECT_EQ(registry.Get("priority_side").edge_type, "priority_side");
  EXPECT_EQ(registry.EdgeTypes().size(), 4u);
  EXPECT_EQ(registry.Find("nothing"), nullptr);
  for (const std::string& name : registry.Names()) {
    const std::vector<OptionDoc> docs =
        registry.Get(name).describe("mpteb." + name + ".");
    ASSERT_FALSE(docs.empty());
    EXPECT_EQ(docs[0].key, "mpteb." + name + ".enabled");
    EXPECT_STREQ(MakeTerm(registry, name, YAML::Node())->Name(), name.c_str());
  }
}

TEST(TermRegistry, ReadsASectionWithItsEnabledSwitch) {
  TermRegistry registry;
  RegisterTerm<RecordingTerm>(&registry);
  const TermInfo& info = registry.Get("recording");
  const TermSetting off = info.read(YamlMap(
      YAML::Load("{enabled: false, tag: 2}"), "f.yaml", "mpteb.recording"));
  EXPECT_FALSE(off.enabled);
  try {
    info.read(YamlMap(YAML::Load("{tags: 2}"), "f.yaml", "mpteb.recording"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("f.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("mpteb.recording.tags"), std::string::npos) << what;
    EXPECT_NE(what.find("did you mean 'tag'"), std::string::npos) << what;
  }
  EXPECT_DEATH(RegisterTerm<RecordingTerm>(&registry), "registered twice");
}

TEST(AddSocialTermEdges, CallsEveryTermPerPoseThenPerPersonInOrder) {
  TermRegistry registry;
  RegisterTerm<RecordingTerm>(&registry);
  auto first = MakeTerm(registry, "recording", YAML::Load("{tag: 1}"));
  auto second = MakeTerm(registry, "recording", YAML::Load("{tag: 2}"));
  TestBand band({0, 0}, {2, 0}, 4, 0.0, 0.5);
  SocialScene scene =
      Scene({Walker(1, {3, 0}, {0, 0}), Walker(2, {3, 1}, {0, 0})});
  scene.horizon = 0.9;  // poses 1 (0.5 s) and 2 (1.0 s): only pose 1
  AddSocialTermEdges(scene, {first.get(), second.get()}, &band.graph,
                     band.poses, band.dts, 1.0);
  EXPECT_EQ(static_cast<const RecordingTerm*>(first.get())->log(),
            "p1@1 h1.0 h1.1 ");
  scene.horizon = 6.0;
  scene.people_in_edges = false;
  AddSocialTermEdges(scene, {second.get()}, &band.graph, band.poses, band.dts,
                     1.0);
  EXPECT_EQ(static_cast<const RecordingTerm*>(second.get())->log(),
            "p1@2 h1.0 h1.1 p1@2 p2@2 ");
}

TEST(TermGraph, ReusesTheGraphsHumanVertices) {
  Graph graph;
  {
    TermGraph sink(&graph, 1.0);
    sink.Human({1, 2}, 7, 0.5);
    sink.Human({3, 4}, 8, 1.0);
  }
  ASSERT_EQ(graph.NumVertices(), 2);
  TermGraph again(&graph, 1.0);
  VertexHuman* h = again.Human({5, 6}, 9, 1.5, 2);
  EXPECT_EQ(graph.NumVertices(), 2);
  EXPECT_EQ(h->position(), Eigen::Vector2d(5, 6));
  EXPECT_EQ(h->person_id(), 9);
  EXPECT_EQ(h->sample(), 2);
  again.Human({0, 0}, 1, 0.0);
  again.Human({0, 0}, 1, 0.0);
  EXPECT_EQ(graph.NumVertices(), 3);
}

}  // namespace
}  // namespace mpteb
