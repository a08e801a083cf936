#include "framework/edge_config.h"

#include "edges/builtin_edges.h"
#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& yaml) {
  try {
    EdgeConfig::FromYaml(YAML::Load(yaml), BuiltinEdgeRegistry(), "sweep.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(EdgeConfig, ParsesSwitchesAndScales) {
  const EdgeConfig config = EdgeConfig::FromYaml(
      YAML::Load("{shortest_path: {enabled: false}, "
                 "time_optimal: {weight_scale: 2.5}}"),
      BuiltinEdgeRegistry(), "sweep.yaml");
  EXPECT_FALSE(config.Enabled("shortest_path"));
  EXPECT_TRUE(config.Enabled("time_optimal"));
  EXPECT_DOUBLE_EQ(config.WeightScale("time_optimal"), 2.5);
  EXPECT_DOUBLE_EQ(config.WeightScale("shortest_path"), 1.0);
  // Types not mentioned are on with scale 1.
  EXPECT_TRUE(config.Enabled("anything_else"));
}

TEST(EdgeConfig, UnknownEdgeNameListsKnownNames) {
  const std::string error = ErrorOf("{shortest_pat: {enabled: false}}");
  EXPECT_THAT(error, HasSubstr("sweep.yaml"));
  EXPECT_THAT(error, HasSubstr("edges.shortest_pat"));
  EXPECT_THAT(error, HasSubstr("did you mean 'shortest_path'"));
  EXPECT_THAT(error, HasSubstr("shortest_path, time_optimal"));
}

TEST(EdgeConfig, BadKeysAndValuesAreErrors) {
  EXPECT_THAT(ErrorOf("{time_optimal: {enable: false}}"),
              HasSubstr("edges.time_optimal.enable': unknown key (did you "
                        "mean 'enabled'?)"));
  EXPECT_THAT(ErrorOf("{time_optimal: {weight_scale: -1}}"),
              HasSubstr("edges.time_optimal.weight_scale': expected a number "
                        "in [0, 1e+09], got -1"));
  EXPECT_THAT(ErrorOf("{time_optimal: {weight_scale: .nan}}"),
              HasSubstr("finite"));
  EXPECT_THAT(ErrorOf("{time_optimal: {enabled: maybe}}"),
              HasSubstr("expected true or false"));
  EXPECT_THAT(ErrorOf("[1, 2]"), HasSubstr("expected a map"));
}

}  // namespace
}  // namespace mpteb
