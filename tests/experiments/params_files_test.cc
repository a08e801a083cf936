// The committed parameter files: every run of every ablation and
// development file has parameters the planners accept, and the presets say
// what they claim.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "experiments/experiment.h"
#include "framework/options.h"
#include "framework/yaml_include.h"
#include "gtest/gtest.h"
#include "planners/mpteb_config.h"
#include "planners/planner_factory.h"

namespace mpteb {
namespace {

namespace fs = std::filesystem;

fs::path ExperimentsDirectory() {
  return fs::path(DefaultScenarioDirectory()).parent_path();
}

TEST(ParameterFiles, EveryRunOfEveryExperimentFileReads) {
  int runs = 0;
  for (const char* sub : {"ablations", "development"}) {
    for (const auto& entry :
         fs::directory_iterator(ExperimentsDirectory() / sub)) {
      if (entry.path().extension() != ".yaml") continue;
      SCOPED_TRACE(entry.path().string());
      std::set<std::string> cells;
      for (const RunSpec& run : ExpandGrid(LoadExperiment(entry.path()))) {
        if (!cells.insert(run.variant + "/" + run.planner).second) continue;
        EXPECT_NO_THROW(ReadPlannerParams(run.params, run.variant))
            << run.variant;
        ++runs;
      }
    }
  }
  EXPECT_GT(runs, 100);
}

// The YAML value at the dotted `key` as params --list writes it; "" when
// it is not in the file.
std::string ValueAt(const YAML::Node& root, const std::string& key) {
  YAML::Node node = YAML::Clone(root);
  size_t start = 0;
  while (start <= key.size()) {
    const size_t dot = std::min(key.find('.', start), key.size());
    const YAML::Node child = node[key.substr(start, dot - start)];
    if (!child) return "";
    node = child;
    start = dot + 1;
  }
  if (node.IsSequence()) {
    std::string list;
    for (const YAML::Node& item : node) {
      list += (list.empty() ? "" : ", ") + item.as<std::string>();
    }
    return "[" + list + "]";
  }
  const std::string text = node.as<std::string>();
  double number = 0.0;
  if (YAML::convert<double>::decode(node, number) && text != "true" &&
      text != "false") {
    return FormatOptionValue(number);
  }
  return text;
}

// presets/defaults.yaml writes out the code's defaults: every key of the
// mpteb section (the listed terms' sections too) at its default.
TEST(ParameterFiles, TheDefaultsPresetIsTheCodesDefaults) {
  const YAML::Node preset = LoadYamlFileWithIncludes(
      (ExperimentsDirectory() / "presets" / "defaults.yaml").string());
  const MptebConfig defaults;
  int checked = 0;
  for (const OptionDoc& doc : defaults.Describe("mpteb.")) {
    if (doc.key.rfind("mpteb.personal_space.", 0) == 0) continue;  // unlisted
    EXPECT_EQ(ValueAt(preset, doc.key), doc.default_value) << doc.key;
    ++checked;
  }
  EXPECT_GE(checked, 40);
  // And it reads as it is.
  EXPECT_NO_THROW(ReadPlannerParams(preset, "presets/defaults.yaml"));
}

TEST(ParameterFiles, ThePaperPresetIsEq8sTermsAlone) {
  const PlannerParams params = ReadPlannerParams(
      LoadYamlFileWithIncludes(
          (ExperimentsDirectory() / "presets" / "paper_eq8.yaml").string()),
      "presets/paper_eq8.yaml");
  EXPECT_EQ(params.mpteb.terms,
            (std::vector<std::string>{"human_like", "predicted_human",
                                      "priority_side"}));
  EXPECT_FALSE(params.mpteb.give_way.enabled);
  EXPECT_FALSE(params.mpteb.selection.clear_of_predictions);
  EXPECT_DOUBLE_EQ(params.mpteb.weight_optimaltime, 1.0);
}

}  // namespace
}  // namespace mpteb
