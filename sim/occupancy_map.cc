#include "sim/occupancy_map.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "framework/input_error.h"
#include "framework/yaml_util.h"
#include "glog/logging.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "sim/yaml_helpers.h"

namespace mpteb {
namespace sim {
namespace {

// map_server writes negate as 0 or 1; YAML booleans are accepted too.
bool GetZeroOneOrBool(const YamlMap& map, const std::string& key) {
  if (!map.Has(key)) return false;
  const YAML::Node node = map.node()[key];
  int value = 0;
  if (node.IsScalar() && YAML::convert<int>::decode(node, value)) {
    if (value != 0 && value != 1) map.Fail(key, "expected 0, 1, true or false");
    return value == 1;
  }
  return map.GetBool(key);
}

class LocalToWorld {
 public:
  explicit LocalToWorld(const Eigen::Vector3d& origin)
      : origin_(origin.head<2>()),
        c_(std::cos(origin.z())),
        s_(std::sin(origin.z())) {}
  Eigen::Vector2d operator()(double x, double y) const {
    return origin_ + Eigen::Vector2d(c_ * x - s_ * y, s_ * x + c_ * y);
  }

 private:
  Eigen::Vector2d origin_;
  double c_;
  double s_;
};

Obstacles ToBoxes(const OccupancyGrid& grid) {
  const cv::Mat& m = grid.occupied;
  const int rows = m.rows;
  const double res = grid.resolution;
  const LocalToWorld to_world(grid.origin);
  struct Open {
    int r0;
    bool continued;
  };
  // Runs [c0, c1) open on the previous row, with the row they started on.
  std::map<std::pair<int, int>, Open> open;
  Obstacles boxes;
  auto emit = [&](int c0, int c1, int r0, int r1) {
    const double x0 = c0 * res;
    const double x1 = c1 * res;
    const double y0 = (rows - r1) * res;
    const double y1 = (rows - r0) * res;
    boxes.push_back(Obstacle::Polygon({to_world(x0, y0), to_world(x1, y0),
                                       to_world(x1, y1), to_world(x0, y1)}));
  };
  for (int r = 0; r <= rows; ++r) {
    for (auto& item : open) item.second.continued = false;
    std::vector<std::pair<int, int>> started;
    if (r < rows) {
      const uint8_t* row = m.ptr<uint8_t>(r);
      int c = 0;
      while (c < m.cols) {
        if (row[c] == 0) {
          ++c;
          continue;
        }
        const int c0 = c;
        while (c < m.cols && row[c] != 0) ++c;
        const auto key = std::make_pair(c0, c);
        auto it = open.find(key);
        if (it != open.end()) {
          it->second.continued = true;
        } else {
          started.push_back(key);
        }
      }
    }
    for (auto it = open.begin(); it != open.end();) {
      if (!it->second.continued) {
        emit(it->first.first, it->first.second, it->second.r0, r);
        it = open.erase(it);
      } else {
        ++it;
      }
    }
    for (const auto& key : started) open[key] = Open{r, true};
  }
  return boxes;
}

// Moves each vertex of the closed polygon by `h` along the mitred normal,
// to the polygon's right-hand side for positive h when it runs
// counter-clockwise (i.e. outward).
std::vector<Eigen::Vector2d> Offset(const std::vector<Eigen::Vector2d>& poly,
                                    double h) {
  const size_t n = poly.size();
  std::vector<Eigen::Vector2d> out(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = poly[(i + n - 1) % n];
    const Eigen::Vector2d& cur = poly[i];
    const Eigen::Vector2d& next = poly[(i + 1) % n];
    Eigen::Vector2d d1 = (cur - prev).normalized();
    Eigen::Vector2d d2 = (next - cur).normalized();
    const Eigen::Vector2d n1(d1.y(), -d1.x());
    const Eigen::Vector2d n2(d2.y(), -d2.x());
    // Spikes would send the mitre far away; cap it.
    const double denom = std::max(0.25, 1.0 + n1.dot(n2));
    out[i] = cur + h * (n1 + n2) / denom;
  }
  return out;
}

double SignedArea(const std::vector<Eigen::Vector2d>& poly) {
  double area = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * area;
}

Obstacles ToContours(const OccupancyGrid& grid, double simplify_cells) {
  // Upsampling twice makes every blob at least two pixels thick, so that
  // its contour through pixel centres is a proper polygon, a quarter cell
  // inside the cells' edges; the offset below restores the edges.
  cv::Mat up;
  cv::resize(grid.occupied, up, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
  cv::Mat padded;
  cv::copyMakeBorder(up, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(padded, contours, hierarchy, cv::RETR_CCOMP,
                   cv::CHAIN_APPROX_SIMPLE);
  const double half_res = 0.5 * grid.resolution;
  const int up_rows = up.rows;
  const LocalToWorld to_world(grid.origin);
  auto to_local = [&](const cv::Point& p) {
    return Eigen::Vector2d((p.x - 1 + 0.5) * half_res,
                           (up_rows - (p.y - 1) - 0.5) * half_res);
  };
  // Polygon of contour i in local metres, offset away from the occupied side.
  auto polygon = [&](int i, bool is_hole) {
    std::vector<cv::Point> approx;
    cv::approxPolyDP(contours[i], approx, 2.0 * simplify_cells, true);
    if (approx.size() < 3) approx = contours[i];
    std::vector<Eigen::Vector2d> poly;
    for (const cv::Point& p : approx) poly.push_back(to_local(p));
    if (poly.size() < 3) return poly;
    const double sign = SignedArea(poly) > 0.0 ? 1.0 : -1.0;
    // Outward for a blob, into the hole for a hole.
    poly = Offset(poly, (is_hole ? -0.5 : 0.5) * half_res * sign);
    for (Eigen::Vector2d& p : poly) p = to_world(p.x(), p.y());
    return poly;
  };
  Obstacles obstacles;
  auto add_segments = [&](const std::vector<Eigen::Vector2d>& poly) {
    for (size_t k = 0; k < poly.size(); ++k) {
      const Eigen::Vector2d& a = poly[k];
      const Eigen::Vector2d& b = poly[(k + 1) % poly.size()];
      obstacles.push_back(Obstacle::Segment(a.x(), a.y(), b.x(), b.y()));
    }
  };
  for (int i = 0; i < static_cast<int>(contours.size()); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // holes are handled with their blob
    std::vector<Eigen::Vector2d> outer = polygon(i, false);
    const bool has_holes = hierarchy[i][2] >= 0;
    if (outer.size() < 3) {
      // Cannot happen after upsampling; keep the cells' bounding box anyway.
      const cv::Rect r = cv::boundingRect(contours[i]);
      const double x0 = (r.x - 1) * half_res;
      const double x1 = (r.x - 1 + r.width) * half_res;
      const double y1 = (up_rows - (r.y - 1)) * half_res;
      const double y0 = (up_rows - (r.y - 1 + r.height)) * half_res;
      obstacles.push_back(Obstacle::Polygon({to_world(x0, y0), to_world(x1, y0),
                                             to_world(x1, y1), to_world(x0, y1)}));
      continue;
    }
    if (!has_holes) {
      obstacles.push_back(Obstacle::Polygon(std::move(outer)));
      continue;
    }
    // A polygon would fill its holes (the free inside of a room): keep the
    // boundaries as segments instead.
    add_segments(outer);
    for (int child = hierarchy[i][2]; child >= 0; child = hierarchy[child][0]) {
      const std::vector<Eigen::Vector2d> hole = polygon(child, true);
      if (hole.size() >= 2) add_segments(hole);
    }
  }
  return obstacles;
}

}  // namespace

OccupancyGrid LoadOccupancyGrid(const std::string& yaml_path) {
  const YamlMap map(LoadYamlFile(yaml_path), yaml_path);
  map.CheckKeys({"image", "resolution", "origin", "occupied_thresh",
                 "free_thresh", "negate", "mode"});
  OccupancyGrid grid;
  grid.resolution = map.GetDouble("resolution", 1e-4, 100.0);
  const std::vector<double> origin = map.GetDoubles("origin", 3);
  grid.origin = Eigen::Vector3d(origin[0], origin[1], origin[2]);
  const double occupied_thresh = map.GetDouble("occupied_thresh", 0.65, 0.0, 1.0);
  const double free_thresh = map.GetDouble("free_thresh", 0.196, 0.0, 1.0);
  if (free_thresh > occupied_thresh) {
    map.Fail("free_thresh", "must not exceed occupied_thresh");
  }
  map.GetEnum("mode", {"trinary", "scale", "raw"}, "trinary");
  const bool negate = GetZeroOneOrBool(map, "negate");
  const std::string image_path =
      ResolvePath(DirectoryOf(yaml_path), map.GetString("image"));
  const cv::Mat image = cv::imread(image_path, cv::IMREAD_GRAYSCALE);
  if (image.empty()) {
    map.Fail("image", "cannot read image '" + image_path +
                          "' (expected a PGM or PNG file)");
  }
  // p > occupied_thresh, p = (255 - v) / 255 (or v / 255 when negated).
  grid.occupied = cv::Mat::zeros(image.size(), CV_8U);
  for (int r = 0; r < image.rows; ++r) {
    const uint8_t* in = image.ptr<uint8_t>(r);
    uint8_t* out = grid.occupied.ptr<uint8_t>(r);
    for (int c = 0; c < image.cols; ++c) {
      const double p = negate ? in[c] / 255.0 : (255.0 - in[c]) / 255.0;
      out[c] = p > occupied_thresh ? 255 : 0;
    }
  }
  return grid;
}

Obstacles OccupancyGridToObstacles(const OccupancyGrid& grid,
                                   MapConversion conversion,
                                   double simplify_cells) {
  CHECK_EQ(grid.occupied.type(), CV_8U);
  CHECK_GT(grid.resolution, 0.0);
  if (grid.occupied.empty()) return {};
  return conversion == MapConversion::kBoxes
             ? ToBoxes(grid)
             : ToContours(grid, simplify_cells);
}

}  // namespace sim
}  // namespace mpteb
