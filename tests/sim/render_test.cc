#include "sim/render.h"

#include <filesystem>

#include "framework/input_error.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/videoio.hpp"
#include "sim/simulator.h"
#include "tests/sim/test_util.h"

namespace mpteb {
namespace sim {
namespace {

int CountColour(const cv::Mat& image, const cv::Scalar& colour) {
  const cv::Vec3b c(colour[0], colour[1], colour[2]);
  int n = 0;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) n += image.at<cv::Vec3b>(v, u) == c;
  }
  return n;
}

Simulator BoxAndOnePerson() {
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
  return Simulator(std::move(s));
}

TEST(RenderTest, FrameDrawsTheWorldWhereTheCanvasMapsIt) {
  Simulator sim = BoxAndOnePerson();
  for (int k = 0; k < 30; ++k) sim.Step(0.4, 0.1);
  RenderOptions options;
  options.pixels_per_meter = 40;
  Canvas canvas(EpisodeBounds(sim.world(), sim.log()), options);
  DrawFrame(&canvas, sim.world(), sim.log(), 10, {}, {}, options);
  // The box is grey at its centre (2.5, 1.5); the person is filled in its
  // colour at its position at row 10.
  const cv::Point box = canvas.Px(Eigen::Vector2d(2.5, 1.5));
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(box), cv::Vec3b(90, 90, 90));
  const cv::Point person = canvas.Px(sim.log().PersonPosition(10, 0));
  const cv::Scalar c = PersonColour(1);
  EXPECT_EQ(canvas.image().at<cv::Vec3b>(person), cv::Vec3b(c[0], c[1], c[2]));
}

TEST(RenderTest, EpisodeFigureHasGoalClosestApproachAndAxes) {
  Simulator sim = BoxAndOnePerson();
  for (int k = 0; k < 30; ++k) sim.Step(0.4, 0.1);
  PredictedPath predicted;
  predicted.id = 1;
  predicted.points = {{1, -2}, {0, -2}, {-1, -2}};
  RenderOptions options;
  options.pixels_per_meter = 40;
  EpisodeNotes notes;
  notes.caption = {"box, planner none, seed 0: ended"};
  notes.goal = Eigen::Vector2d(4.0, 0.0);
  notes.goal_tolerance = 0.2;
  const cv::Mat image =
      RenderEpisode(sim.world(), sim.log(), {predicted}, notes, options);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.type(), CV_8UC3);
  const Canvas bare(EpisodeBounds(sim.world(), sim.log()), options);
  // Axes on the left and below, caption above, legend below.
  EXPECT_GE(image.cols, bare.image().cols + 46);
  EXPECT_GT(image.rows, bare.image().rows + 16 + 34 + 17 + 18);
  EXPECT_GT(CountColour(image, kGoalColour), 20);
  EXPECT_GT(CountColour(image, kCollisionColour), 10);  // closest approach
  const ClosestApproach closest = FindClosestApproach(sim.log());
  ASSERT_GE(closest.step, 0);
  EXPECT_EQ(closest.person, 0);

  ScopedTempDir dir;
  WritePng(dir.Path("episode.png"), image);
  const cv::Mat back = cv::imread(dir.Path("episode.png"));
  EXPECT_EQ(back.size(), image.size());
}

TEST(RenderTest, WritesAviAndMp4VideosOfOneFrameSize) {
  Simulator sim = BoxAndOnePerson();
  for (int k = 0; k < 30; ++k) sim.Step(0.4, 0.1);
  RenderOptions options;
  options.pixels_per_meter = 40;
  ScopedTempDir dir;
  WriteEpisodeVideo(dir.Path("episode.avi"), sim.world(), sim.log(), 4, 10.0,
                    options);
  EXPECT_GT(std::filesystem::file_size(dir.Path("episode.avi")), 1000u);
  {
    VideoRecorder recorder(dir.Path("episode.mp4"),
                           EpisodeBounds(sim.world(), sim.log()), 10.0,
                           options);
    for (int k = 0; k < sim.log().num_steps(); k += 5) {
      // A status too long for the frame is cut, not a wider frame.
      recorder.AddFrame(sim.world(), sim.log(), k, {}, {},
                        std::string(k * 10, 'x'));
    }
    EXPECT_EQ(recorder.frames(), (sim.log().num_steps() + 4) / 5);
  }
  cv::VideoCapture capture(dir.Path("episode.mp4"));
  ASSERT_TRUE(capture.isOpened());
  cv::Mat frame;
  int frames = 0;
  while (capture.read(frame)) ++frames;
  EXPECT_EQ(frames, (sim.log().num_steps() + 4) / 5);
}

TEST(RenderTest, AVideoThatCannotBeWrittenIsAnInputError) {
  Simulator sim = BoxAndOnePerson();
  EXPECT_THROW(VideoRecorder("/nonexistent_dir/x/episode.mp4",
                             EpisodeBounds(sim.world(), sim.log()), 10.0),
               InputError);
}

TEST(RenderTest, ClosestApproachSkipsAbsentPeople) {
  EpisodeLog log;
  log.robot_radius = 0.2;
  log.person_ids = {7, 8};
  log.person_radii = {0.3, 0.3};
  for (int k = 0; k < 3; ++k) {
    log.times.push_back(0.1 * k);
    RobotState r;
    r.x = 0.0;
    log.robot.push_back(r);
  }
  // Person 7 at 3, 1, 2 m; person 8 at 0.6 m but absent at that step.
  const double d7[] = {3.0, 1.0, 2.0};
  const double d8[] = {0.6, 4.0, 4.0};
  for (int k = 0; k < 3; ++k) {
    log.person_positions.push_back({d7[k], 0.0});
    log.person_positions.push_back({d8[k], 0.0});
    log.person_velocities.push_back({0.0, 0.0});
    log.person_velocities.push_back({0.0, 0.0});
    log.person_active.push_back(1);
    log.person_active.push_back(k == 0 ? 0 : 1);
  }
  const ClosestApproach c = FindClosestApproach(log);
  EXPECT_EQ(c.step, 1);
  EXPECT_EQ(c.person, 0);
  EXPECT_NEAR(c.surface_distance, 1.0 - 0.3 - 0.2, 1e-12);
  EXPECT_EQ(FindClosestApproach(EpisodeLog()).step, -1);
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
