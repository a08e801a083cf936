#include "predictors/trajectory_dataset.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "framework/input_error.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace mpteb {
namespace {

using ::testing::HasSubstr;

const std::string kDataRoot = std::string(MPTEB_SOURCE_DIR) + "/data/eth_ucy";

struct SplitCount {
  const char* scene;
  int windows;
  int persons;
};

class EthUcyTestSplitTest : public ::testing::TestWithParam<SplitCount> {};

// Social GAN's counts of the test splits at pred_len 12 (person-windows).
TEST_P(EthUcyTestSplitTest, MatchesSganCounts) {
  const SplitCount& expected = GetParam();
  const TrajectoryDataset dataset = TrajectoryDataset::LoadDirectory(
      EthUcyDirectory(kDataRoot, expected.scene, "test"));
  EXPECT_EQ(dataset.num_persons(), expected.persons);
  EXPECT_EQ(dataset.num_windows(), expected.windows);
  for (const TrajectoryWindow& window : dataset.windows()) {
    ASSERT_GE(window.size(), 2);
    ASSERT_EQ(window.observed.size(), window.person_ids.size());
  }
}

INSTANTIATE_TEST_SUITE_P(AllScenes, EthUcyTestSplitTest,
                         ::testing::Values(SplitCount{"eth", 70, 181},
                                           SplitCount{"hotel", 301, 1053},
                                           SplitCount{"univ", 947, 24334},
                                           SplitCount{"zara1", 602, 2253},
                                           SplitCount{"zara2", 921, 5833}),
                         [](const auto& info) {
                           return std::string(info.param.scene);
                         });

class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("mpteb_dataset_test_" + std::to_string(::getpid()) + "_" +
             std::to_string(counter_++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string file = (path_ / name).string();
    std::ofstream(file) << text;
    return file;
  }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

// Person 1 in frames 0..200 (21 frames), person 2 in 0..190 (20 frames),
// person 3 in 10..200, person 4 in every frame but 100.
std::string HandMadeFile() {
  std::string text;
  char line[128];
  for (int f = 0; f <= 20; ++f) {
    const int frame = 10 * f;
    std::snprintf(line, sizeof(line), "%d\t1.0\t%.6f\t0.0\n", frame,
                  0.123456 * f);
    text += line;
    if (f <= 19) {
      std::snprintf(line, sizeof(line), "%d\t2.0\t0.0\t%.1f\n", frame, 1.0 * f);
      text += line;
    }
    if (f >= 1) {
      std::snprintf(line, sizeof(line), "%d\t3.0\t5.0\t%.1f\n", frame,
                    -0.5 * f);
      text += line;
    }
    if (f != 10) {
      std::snprintf(line, sizeof(line), "%d 4.0 9.0 9.0\n", frame);
      text += line;
    }
  }
  return text;
}

TEST(TrajectoryDatasetTest, AppliesSgansWindowRule) {
  TempDir dir;
  dir.Write("a.txt", HandMadeFile());
  const TrajectoryDataset dataset =
      TrajectoryDataset::LoadDirectory(dir.path());
  // 21 frames: windows start at frames 0 and 1.  Window 0 has persons 1 and
  // 2 (3 starts late, 4 misses a frame); window 1 has 1 and 3.
  ASSERT_EQ(dataset.num_windows(), 2);
  EXPECT_EQ(dataset.num_persons(), 4);
  const TrajectoryWindow& w0 = dataset.windows()[0];
  EXPECT_EQ(w0.person_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(w0.first_frame, 0);
  // Coordinates rounded to 4 decimals: 0.123456 * 3 = 0.370368 -> 0.3704.
  EXPECT_DOUBLE_EQ(w0.observed[0](0, 3), 0.3704);
  EXPECT_DOUBLE_EQ(w0.future[1](1, 11), 19.0);
  const TrajectoryWindow& w1 = dataset.windows()[1];
  EXPECT_EQ(w1.person_ids, (std::vector<int>{1, 3}));
  EXPECT_DOUBLE_EQ(w1.observed[1](1, 0), -0.5);
  EXPECT_DOUBLE_EQ(w1.future[1](1, 11), -10.0);
  const ObservedScene scene = WindowScene(w1);
  EXPECT_EQ(scene.ids, w1.person_ids);
  EXPECT_NEAR(scene.last_stamps[0], 8 * 0.4, 1e-12);

  // min_persons 2 asks for more than two persons: none left.
  TrajectoryDataset::Options options;
  options.min_persons = 2;
  EXPECT_EQ(TrajectoryDataset::LoadDirectory(dir.path(), options).num_windows(),
            0);
  options = TrajectoryDataset::Options();
  options.max_windows = 1;
  EXPECT_EQ(TrajectoryDataset::LoadDirectory(dir.path(), options).num_windows(),
            1);
}

TEST(TrajectoryDatasetTest, ReportsBadFiles) {
  TempDir dir;
  const std::string file =
      dir.Write("bad.txt", "0\t1\t2.0\t3.0\n10\t1\tx\t3\n");
  try {
    TrajectoryDataset::LoadFiles({file}, TrajectoryDataset::Options());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.txt: line 2"));
  }
  dir.Write("bad.txt", "0\t1\t2.0\n");
  EXPECT_THROW(TrajectoryDataset::LoadDirectory(dir.path()), InputError);
  dir.Write("bad.txt", "0\t1\tnan\t1.0\n");
  EXPECT_THROW(TrajectoryDataset::LoadDirectory(dir.path()), InputError);
  EXPECT_THROW(TrajectoryDataset::LoadDirectory(dir.path() + "/missing"),
               InputError);
}

TEST(EthUcyDirectoryTest, ChecksSceneAndSplit) {
  EXPECT_EQ(EthUcyDirectory("/d", "zara1", "val"), "/d/zara1/val");
  try {
    EthUcyDirectory("/d", "zara3", "test");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown scene 'zara3'"));
    EXPECT_THAT(e.what(), HasSubstr("did you mean"));
  }
  EXPECT_THROW(EthUcyDirectory("/d", "eth", "testing"), InputError);
}

}  // namespace
}  // namespace mpteb
