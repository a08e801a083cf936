#ifndef MPTEB_SIM_FIGURE_H_
#define MPTEB_SIM_FIGURE_H_

// What every top-down picture of the project shares (episode.png, plan.png,
// Table 1's figures, the scenario previews): a canvas in metres over world
// bounds, the palette, and the frame a reader needs around it (axes in
// metres, a caption, a legend).

#include <string>
#include <vector>

#include "Eigen/Core"
#include "opencv2/core.hpp"
#include "sim/world.h"

namespace mpteb {
namespace sim {

struct RenderOptions {
  double pixels_per_meter = 50.0;
  int margin_px = 20;
  // The scale is reduced so that neither side exceeds this.
  int max_size_px = 2000;
  double dash_length = 0.15;  // m, for predicted paths
  bool label_people = true;   // ids beside the people (DrawFrame)
};

// BGR colours.
extern const cv::Scalar kRobotColour;      // blue
extern const cv::Scalar kGoalColour;       // red
extern const cv::Scalar kCollisionColour;  // red
extern const cv::Scalar kTextColour;       // black
// A person's or track's colour (a palette of 8, by id).
cv::Scalar PersonColour(int id);

// The world <-> pixel mapping of an image over `bounds` (y up), with
// drawing helpers in metres.
class Canvas {
 public:
  Canvas(const Bounds& bounds, const RenderOptions& options);

  cv::Point Px(const Eigen::Vector2d& p) const;
  // Pixels of a length in metres (at least 1).
  int Len(double metres) const;
  double scale() const { return scale_; }  // px per m
  int margin() const { return margin_; }
  const Bounds& bounds() const { return bounds_; }
  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }

  void Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            const cv::Scalar& c, int thickness = 2);
  void Dashed(const std::vector<Eigen::Vector2d>& points, const cv::Scalar& c,
              double dash, int thickness = 2);
  void Path(const std::vector<Eigen::Vector2d>& points, const cv::Scalar& c,
            int thickness);
  // An arrow from a to b (head at b).
  void Arrow(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
             const cv::Scalar& c, int thickness = 2);
  void Dot(const Eigen::Vector2d& p, int radius_px, const cv::Scalar& c);
  // Obstacles grey (moving ones orange), open doors thin.
  void Obstacles(const World& world);
  void Obstacles(const std::vector<Obstacle>& obstacles);
  // A disc outline with a heading line.
  void Footprint(const Eigen::Vector2d& p, double theta, double radius,
                 const cv::Scalar& c, int thickness = 2);
  // Text with a white halo, at a pixel position.
  void Text(const std::string& text, const cv::Point& at, const cv::Scalar& c,
            double scale = 0.4);

 private:
  Bounds bounds_;
  int margin_;
  double scale_ = 1.0;
  int width_ = 0;
  int height_ = 0;
  cv::Mat image_;
};

// A legend entry: a sample mark and its text.
struct LegendEntry {
  enum class Mark {
    kRobotStart,  // footprint outline with heading
    kGoal,        // tilted cross in a circle
    kRobotPath,   // solid line with dots
    kPersonPath,  // thin line with dots and an arrow head
    kPerson,      // filled disc
    kWaypoint,    // square
    kDashed,      // dashed line (plans, predictions, routes)
    kClosest,     // the closest approach's line
    kCollision,   // tilted cross
  };
  Mark mark;
  cv::Scalar colour;
  std::string text;
};

// The canvas framed for a reader: axes in metres along the left and bottom
// edges (ticks every 1, 2, 5, 10 or 20 m, at least 40 px apart, labelled
// "x [m]" and "y [m]"), caption lines above (the first one larger) and the
// legend below, two entries per row.  The figure is widened for the text
// when the canvas is narrower; `min_width` widens it further (e.g. to one
// width for every frame of a video).
cv::Mat FrameFigure(const Canvas& canvas,
                    const std::vector<std::string>& caption,
                    const std::vector<LegendEntry>& legend, int min_width = 0);

// The points of `path` up to where it first leaves `bounds` or passes
// through an obstacle of `world` (the last piece cut there), so that a
// prediction is drawn only inside the world.
std::vector<Eigen::Vector2d> ClipToWorld(
    const World& world, const Bounds& bounds,
    const std::vector<Eigen::Vector2d>& path);

}  // namespace sim
}  // namespace mpteb

#endif  // MPTEB_SIM_FIGURE_H_
