#include "sim/figure.h"

#include "gtest/gtest.h"

namespace mpteb {
namespace sim {
namespace {

Bounds Box(double x0, double y0, double x1, double y1) {
  Bounds b;
  b.Extend(Eigen::Vector2d(x0, y0));
  b.Extend(Eigen::Vector2d(x1, y1));
  return b;
}

TEST(FigureTest, CanvasMapsMetresToPixelsWithYUp) {
  RenderOptions options;
  options.pixels_per_meter = 50;
  options.margin_px = 20;
  const Canvas canvas(Box(0, 0, 4, 2), options);
  EXPECT_EQ(canvas.image().cols, 4 * 50 + 40);
  EXPECT_EQ(canvas.image().rows, 2 * 50 + 40);
  EXPECT_EQ(canvas.Px(Eigen::Vector2d(0, 0)), cv::Point(20, 120));
  EXPECT_EQ(canvas.Px(Eigen::Vector2d(4, 2)), cv::Point(220, 20));
  EXPECT_EQ(canvas.Len(0.1), 5);
  EXPECT_EQ(canvas.Len(0.0), 1);
}

TEST(FigureTest, LargeWorldsAreScaledToTheMaximumSize) {
  RenderOptions options;
  options.pixels_per_meter = 50;
  options.max_size_px = 500;
  const Canvas canvas(Box(0, 0, 100, 10), options);
  EXPECT_DOUBLE_EQ(canvas.scale(), 5.0);
  EXPECT_LE(canvas.image().cols, 500 + 2 * options.margin_px + 1);
}

TEST(FigureTest, FrameAddsAxesCaptionAndLegend) {
  RenderOptions options;
  options.pixels_per_meter = 50;
  const Canvas canvas(Box(0, 0, 4, 2), options);
  const std::vector<LegendEntry> legend = {
      {LegendEntry::Mark::kRobotStart, kRobotColour, "start"},
      {LegendEntry::Mark::kGoal, kGoalColour, "goal"},
      {LegendEntry::Mark::kDashed, kRobotColour, "plan"}};
  const cv::Mat framed = FrameFigure(canvas, {"title", "second line"}, legend);
  const int caption = 8 + 2 * 17;
  const int legend_height = 8 + 2 * 18;  // 3 entries, 2 per row
  EXPECT_EQ(framed.rows,
            caption + 16 + canvas.image().rows + 34 + legend_height);
  EXPECT_GE(framed.cols, canvas.image().cols + 46);
  // The y axis: a black column at x = 46 beside the canvas (no widening
  // here: the canvas is wider than the text).
  ASSERT_EQ(framed.cols, canvas.image().cols + 46);
  const int middle = caption + 16 + canvas.image().rows / 2;
  EXPECT_EQ(framed.at<cv::Vec3b>(middle, 46), cv::Vec3b(0, 0, 0));
  // The x axis: a black row below the canvas.
  EXPECT_EQ(framed.at<cv::Vec3b>(caption + 16 + canvas.image().rows - 1,
                                 46 + canvas.image().cols / 2),
            cv::Vec3b(0, 0, 0));
  // A frame without caption and legend is only the axes.
  const cv::Mat bare = FrameFigure(canvas, {}, {});
  EXPECT_EQ(bare.rows, 16 + canvas.image().rows + 34);
  // min_width widens.
  EXPECT_EQ(FrameFigure(canvas, {}, {}, 1000).cols, 1000);
}

TEST(FigureTest, ClipToWorldStopsAtWallsAndBounds) {
  World world;
  world.AddObstacle(Obstacle::Segment(2, -1, 2, 1));
  const Bounds bounds = Box(-1, -2, 5, 2);
  // Through the wall: cut at x = 2.
  const std::vector<Eigen::Vector2d> through =
      ClipToWorld(world, bounds, {{0, 0}, {1, 0}, {3, 0}, {4, 0}});
  ASSERT_EQ(through.size(), 3u);
  EXPECT_NEAR(through.back().x(), 2.0, 1e-6);
  EXPECT_NEAR(through.back().y(), 0.0, 1e-9);
  // Out of the bounds: cut at y = 2.
  const std::vector<Eigen::Vector2d> out =
      ClipToWorld(world, bounds, {{0, 0}, {0, 1.5}, {0, 4}});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_NEAR(out.back().y(), 2.0, 1e-9);
  // Inside: unchanged.
  const std::vector<Eigen::Vector2d> inside = {{0, 0}, {1, 1}, {1, -1}};
  EXPECT_EQ(ClipToWorld(world, bounds, inside), inside);
  // Starting outside: nothing to draw.
  EXPECT_TRUE(ClipToWorld(world, bounds, {{9, 0}, {0, 0}}).empty());
  EXPECT_TRUE(ClipToWorld(world, bounds, {}).empty());
}

TEST(FigureTest, PersonColoursRepeatEveryEightIdsAndTakeNegativeIds) {
  EXPECT_EQ(PersonColour(1), PersonColour(9));
  EXPECT_NE(PersonColour(1), PersonColour(2));
  EXPECT_EQ(PersonColour(-1), PersonColour(7));
}

}  // namespace
}  // namespace sim
}  // namespace mpteb
