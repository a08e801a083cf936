#include "sim/render.h"

#include <filesystem>

#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "sim/simulator.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

TEST(RenderTest, WritesAnEpisodePngAndAVideo) {
  Scenario s;
  s.lidar.enabled = false;
  s.camera.enabled = false;
  s.perception.mode = PerceptionOptions::Mode::kGroundTruth;
  s.world.AddObstacle(Obstacle::Polygon({{2, 1}, {3, 1}, {3, 2}, {2, 2}}));
  PersonSpec p;
  p.id = 1;
  p.start = Eigen::Vector2d(4, -2);
  p.waypoints = {Eigen::Vector2d(0, -2)};
  s.people = {p};
  Simulator sim(std::move(s));
  for (int k = 0; k < 30; ++k) sim.Step(0.4, 0.1);
  PredictedPath predicted;
  predicted.id = 1;
  predicted.points = {{1, -2}, {0, -2}, {-1, -2}};
  RenderOptions options;
  options.pixels_per_meter = 40;
  const cv::Mat image = RenderEpisode(sim.world(), sim.log(), {predicted}, options);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.type(), CV_8UC3);
  // The box is drawn grey at its place: centre (2.5, 1.5).
  const Bounds b = EpisodeBounds(sim.world(), sim.log());
  const int u = static_cast<int>(options.margin_px + (2.5 - b.min.x()) * 40);
  const int v = static_cast<int>(image.rows - options.margin_px - (1.5 - b.min.y()) * 40);
  EXPECT_EQ(image.at<cv::Vec3b>(v, u), cv::Vec3b(90, 90, 90));

  ScopedTempDir dir;
  WritePng(dir.Path("episode.png"), image);
  const cv::Mat back = cv::imread(dir.Path("episode.png"));
  EXPECT_EQ(back.size(), image.size());

  WriteEpisodeVideo(dir.Path("episode.avi"), sim.world(), sim.log(), 4, 10.0, options);
  EXPECT_GT(std::filesystem::file_size(dir.Path("episode.avi")), 1000u);
  const cv::Mat frame = RenderFrame(sim.world(), b, sim.log(), 10, sim.tracks(), {predicted}, options);
  EXPECT_EQ(frame.size(), image.size());
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
