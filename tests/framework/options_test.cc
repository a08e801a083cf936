#include "framework/options.h"

#include <string>

#include "framework/input_error.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

struct Inner {
  bool enabled = false;
  double width = 2.5;
};

struct Config {
  double speed = 0.4;
  double weight = 1.0;
  int count = 3;
  bool strict = false;
  std::string side = "right";
  Inner inner;
};

const OptionTable<Config>& Table() {
  static const auto* const inner =
      &(*new OptionTable<Inner>())
           .Bool("enabled", &Inner::enabled, "use the width")
           .Double("width", &Inner::width, "m", 0.0, 10.0, "the width");
  static const auto* const table =
      &(*new OptionTable<Config>())
           .Double("speed", &Config::speed, "m/s", 0.0, 2.0, "speed limit")
           .Positive("weight", &Config::weight, "", 100.0, "a weight")
           .Int("count", &Config::count, "", 1, 10, "how many")
           .Bool("strict", &Config::strict, "no tolerance")
           .Enum("side", &Config::side, {"right", "left"}, "which side")
           .Group("inner", &Config::inner, inner)
           .Renamed("max_speed", "limits.speed")
           .Check([](const YamlMap& map, const Config& c) {
             if (c.inner.enabled && c.inner.width < c.speed) {
               map.Fail("inner", "width below speed");
             }
           });
  return *table;
}

std::string ReadError(const std::string& yaml) {
  Config config;
  try {
    Table().Read(YamlMap(YAML::Load(yaml), "f.yaml", "limits"), &config);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OptionTable, ReadsPresentKeysAndKeepsTheOthers) {
  Config config;
  Table().Read(YamlMap(YAML::Load("{speed: 1.5, side: left, inner: {enabled: "
                                  "true}}"),
                       "f.yaml", "limits"),
               &config);
  EXPECT_DOUBLE_EQ(config.speed, 1.5);
  EXPECT_EQ(config.side, "left");
  EXPECT_TRUE(config.inner.enabled);
  EXPECT_DOUBLE_EQ(config.inner.width, 2.5);
  EXPECT_EQ(config.count, 3);
  EXPECT_DOUBLE_EQ(config.weight, 1.0);
}

TEST(OptionTable, ErrorsNameTheDottedKeyAndWhatIsAllowed) {
  const std::string range = ReadError("{speed: 3}");
  EXPECT_NE(range.find("f.yaml"), std::string::npos) << range;
  EXPECT_NE(range.find("limits.speed"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 2]"), std::string::npos) << range;
  const std::string nested = ReadError("{inner: {width: -1}}");
  EXPECT_NE(nested.find("limits.inner.width"), std::string::npos) << nested;
  const std::string unknown = ReadError("{sped: 1}");
  EXPECT_NE(unknown.find("did you mean 'speed'"), std::string::npos) << unknown;
  const std::string renamed = ReadError("{max_speed: 1}");
  EXPECT_NE(renamed.find("limits.max_speed"), std::string::npos) << renamed;
  EXPECT_NE(renamed.find("renamed: use limits.speed"), std::string::npos)
      << renamed;
  const std::string zero = ReadError("{weight: 0}");
  EXPECT_NE(zero.find("limits.weight"), std::string::npos) << zero;
  EXPECT_NE(zero.find("(0, 100]"), std::string::npos) << zero;
  const std::string scalar = ReadError("{inner: true}");
  EXPECT_NE(scalar.find("expected a map with the keys enabled, width"),
            std::string::npos)
      << scalar;
  const std::string check = ReadError(
      "{speed: 1.9, inner: {enabled: true, "
      "width: 1}}");
  EXPECT_NE(check.find("width below speed"), std::string::npos) << check;
  EXPECT_NE(ReadError("{side: up}").find("right"), std::string::npos);
  EXPECT_EQ(ReadError("{count: 10}"), "no error");
}

TEST(OptionTable, DescribesEveryKeyWithItsDefault) {
  std::vector<OptionDoc> docs;
  Table().Describe(Config(), "limits.", &docs);
  ASSERT_EQ(docs.size(), 7u);
  EXPECT_EQ(docs[0].key, "limits.speed");
  EXPECT_EQ(docs[0].default_value, "0.4");
  EXPECT_EQ(docs[0].unit, "m/s");
  EXPECT_EQ(docs[0].range, "[0, 2]");
  EXPECT_EQ(docs[0].help, "speed limit");
  EXPECT_EQ(docs[1].range, "(0, 100]");
  EXPECT_EQ(docs[3].default_value, "false");
  EXPECT_EQ(docs[4].range, "right|left");
  EXPECT_EQ(docs[5].key, "limits.inner.enabled");
  EXPECT_EQ(docs[6].key, "limits.inner.width");
  EXPECT_EQ(docs[6].default_value, "2.5");
  const std::string text = FormatOptionDocs(docs);
  EXPECT_NE(text.find("limits.inner.width"), std::string::npos);
  EXPECT_EQ(FormatOptionRange(0.0, std::numeric_limits<double>::infinity()),
            "[0, inf)");
}

}  // namespace
}  // namespace mpteb
