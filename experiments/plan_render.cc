#include "experiments/plan_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "opencv2/core.hpp"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "sim/figure.h"

namespace mpteb {
namespace {

using sim::Canvas;
using sim::LegendEntry;

const cv::Scalar kBandColours[] = {{200, 90, 30},  {40, 160, 40},
                                   {30, 30, 200},  {160, 40, 160},
                                   {20, 150, 190}, {120, 120, 0}};
const cv::Scalar kDynamicColour(0, 120, 255);
const cv::Scalar kFootprintColour(200, 200, 200);

void DrawFootprint(Canvas* canvas, const RobotFootprint& footprint, double x,
                   double y, double theta, const cv::Scalar& colour) {
  const double c = std::cos(theta), s = std::sin(theta);
  cv::Mat& image = canvas->image();
  switch (footprint.type) {
    case RobotFootprint::Type::kPoint:
      break;
    case RobotFootprint::Type::kCircular:
      cv::circle(image, canvas->Px({x, y}), canvas->Len(footprint.radius),
                 colour, 1, cv::LINE_AA);
      break;
    case RobotFootprint::Type::kTwoCircles:
      cv::circle(image,
                 canvas->Px({x + c * footprint.front_offset,
                             y + s * footprint.front_offset}),
                 canvas->Len(footprint.front_radius), colour, 1, cv::LINE_AA);
      cv::circle(image,
                 canvas->Px({x - c * footprint.rear_offset,
                             y - s * footprint.rear_offset}),
                 canvas->Len(footprint.rear_radius), colour, 1, cv::LINE_AA);
      break;
    case RobotFootprint::Type::kPolygon: {
      std::vector<cv::Point> points;
      for (const Eigen::Vector2d& v : footprint.vertices) {
        points.push_back(
            canvas->Px({x + c * v.x() - s * v.y(), y + s * v.x() + c * v.y()}));
      }
      cv::polylines(image, points, true, colour, 1, cv::LINE_AA);
      break;
    }
  }
}

}  // namespace

bool RenderPlan(const PlanRequest& request, const RobotFootprint& footprint,
                const std::vector<RenderedBand>& bands,
                const std::string& path) {
  sim::Bounds bounds;
  auto extend = [&](const Eigen::Vector2d& p, double pad) {
    bounds.Extend(p - Eigen::Vector2d::Constant(pad));
    bounds.Extend(p + Eigen::Vector2d::Constant(pad));
  };
  extend(Eigen::Vector2d(request.start.x, request.start.y), 1.0);
  extend(Eigen::Vector2d(request.goal.x, request.goal.y), 1.0);
  for (const Obstacle& o : request.obstacles) {
    for (const Eigen::Vector2d& p : o.points) extend(p, o.radius);
  }
  for (const RenderedBand& band : bands) {
    for (const TrajectoryPoint& p : band.points) extend({p.x, p.y}, 0.5);
  }
  for (const PredictedPerson& p : request.people) extend(p.position, 0.5);
  sim::RenderOptions options;
  options.pixels_per_meter = 100.0;
  options.max_size_px = 1200;
  Canvas canvas(bounds, options);

  canvas.Obstacles(request.obstacles);
  bool any_dynamic = false;
  for (const Obstacle& o : request.obstacles) {
    if (!o.IsDynamic()) continue;
    any_dynamic = true;
    const Eigen::Vector2d c = o.Centroid();
    canvas.Arrow(c, c + o.velocity, kDynamicColour, 2);
  }
  // People: where they are, their id, every predicted sample dashed.
  for (const PredictedPerson& p : request.people) {
    const cv::Scalar c = sim::PersonColour(p.id);
    for (const std::vector<Eigen::Vector2d>& sample : p.samples) {
      std::vector<Eigen::Vector2d> points = {p.position};
      points.insert(points.end(), sample.begin(), sample.end());
      canvas.Dashed(points, c, options.dash_length, 1);
    }
    canvas.Dot(p.position, canvas.Len(p.radius), c);
    canvas.Text(std::to_string(p.id),
                canvas.Px(p.position) + cv::Point(canvas.Len(p.radius) + 2, -4),
                c, 0.45);
  }

  // The chosen band last, so that the alternatives never hide it; colours
  // stay by index.
  std::vector<size_t> order;
  for (size_t b = 0; b < bands.size(); ++b) {
    if (!bands[b].chosen) order.push_back(b);
  }
  for (size_t b = 0; b < bands.size(); ++b) {
    if (bands[b].chosen) order.push_back(b);
  }
  for (size_t b : order) {
    const RenderedBand& band = bands[b];
    const cv::Scalar colour = kBandColours[b % 6];
    const int thickness = band.chosen ? 3 : 1;
    // Time marks on the chosen band: every second, or every 5 s on a long
    // band.
    const double duration = band.points.empty() ? 0.0 : band.points.back().t;
    const double mark_period = duration > 12.0 ? 5.0 : 1.0;
    double next_mark = mark_period;
    for (size_t i = 0; i < band.points.size(); ++i) {
      const TrajectoryPoint& p = band.points[i];
      if (band.chosen) {
        DrawFootprint(&canvas, footprint, p.x, p.y, p.theta, kFootprintColour);
      }
      if (i + 1 < band.points.size()) {
        canvas.Line({p.x, p.y}, {band.points[i + 1].x, band.points[i + 1].y},
                    colour, thickness);
      }
      canvas.Dot({p.x, p.y}, band.chosen ? 3 : 2, colour);
      if (band.chosen && p.t >= next_mark - 1e-9) {
        char label[16];
        std::snprintf(label, sizeof(label), "%.0fs", p.t);
        canvas.Text(label, canvas.Px({p.x, p.y}) + cv::Point(5, -8), colour,
                    0.4);
        next_mark = (std::floor(p.t / mark_period + 1e-9) + 1.0) * mark_period;
      }
    }
  }

  const Eigen::Vector2d start(request.start.x, request.start.y);
  const Eigen::Vector2d goal(request.goal.x, request.goal.y);
  canvas.Footprint(start, request.start.theta, 0.2, sim::kRobotColour);
  canvas.Text("start", canvas.Px(start) + cv::Point(-20, canvas.Len(0.2) + 14),
              sim::kRobotColour);
  cv::drawMarker(canvas.image(), canvas.Px(goal), sim::kGoalColour,
                 cv::MARKER_TILTED_CROSS, 14, 2);
  canvas.Arrow(goal,
               goal + 0.5 * Eigen::Vector2d(std::cos(request.goal.theta),
                                            std::sin(request.goal.theta)),
               sim::kGoalColour, 2);
  canvas.Text("goal", canvas.Px(goal) + cv::Point(8, -8), sim::kGoalColour);

  using Mark = LegendEntry::Mark;
  std::vector<LegendEntry> legend = {
      {Mark::kRobotStart, sim::kRobotColour, "start (heading)"},
      {Mark::kGoal, sim::kGoalColour, "goal (arrow: heading)"},
  };
  for (size_t b = 0; b < bands.size(); ++b) {
    std::string text = bands[b].label.empty() ? "planned band" : bands[b].label;
    if (bands[b].chosen) text += " (the chosen band: bold, with time marks)";
    legend.push_back({Mark::kRobotPath, kBandColours[b % 6], text});
  }
  if (!request.people.empty()) {
    legend.push_back({Mark::kDashed, sim::PersonColour(1),
                      "person (id) and each predicted sample"});
  }
  if (any_dynamic) {
    legend.push_back({Mark::kPersonPath, kDynamicColour,
                      "moving obstacle (arrow: 1 s of its velocity)"});
  }
  char caption[160];
  std::snprintf(caption, sizeof(caption),
                "plan from (%.2f, %.2f) to (%.2f, %.2f): %zu band(s), %zu "
                "obstacles, %zu people",
                request.start.x, request.start.y, request.goal.x,
                request.goal.y, bands.size(), request.obstacles.size(),
                request.people.size());
  const cv::Mat figure = sim::FrameFigure(canvas, {caption}, legend);
  try {
    return cv::imwrite(path, figure);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace mpteb
