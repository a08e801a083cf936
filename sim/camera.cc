#include "sim/camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "glog/logging.h"

namespace mpteb {
namespace sim {
namespace {

constexpr int kNoiseTableBits = 17;
constexpr uint32_t kNoiseMask = (1u << kNoiseTableBits) - 1;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

}  // namespace

double CameraOptions::HorizontalFovDeg() const {
  // Outer edges of the first and last pixels.
  const double left = std::atan((cx + 0.5) / fx);
  const double right = std::atan((width - 0.5 - cx) / fx);
  return (left + right) * 180.0 / M_PI;
}

RgbdCamera::RgbdCamera(const CameraOptions& options, uint64_t noise_seed)
    : options_(options) {
  CHECK_GT(options_.width, 0);
  CHECK_GT(options_.height, 0);
  CHECK_GT(options_.fx, 0.0);
  CHECK_GT(options_.fy, 0.0);
  CHECK_GT(options_.max_depth, options_.min_depth);
  column_a_.resize(options_.width);
  for (int u = 0; u < options_.width; ++u) {
    column_a_[u] = (u - options_.cx) / options_.fx;
  }
  std::mt19937_64 rng(noise_seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  noise_table_.resize(kNoiseMask + 1);
  for (float& n : noise_table_) n = normal(rng);
}

void RgbdCamera::Render(const World& world, const std::vector<Body>& bodies,
                        const Eigen::Vector3d& pose, double stamp,
                        std::mt19937_64* rng, CameraFrame* frame) {
  const int width = options_.width;
  const int height = options_.height;
  const double fy = options_.fy;
  const double cy = options_.cy;
  const double z_cam = options_.pose[2];
  const double wall_height = world.wall_height();
  frame->stamp = stamp;
  frame->pose = pose;
  frame->z = z_cam;
  frame->boxes.clear();
  frame->visible_ids.clear();
  frame->depth.create(height, width, CV_32F);

  const uint32_t offset =
      rng != nullptr ? static_cast<uint32_t>((*rng)() & kNoiseMask) : 0u;
  const bool noisy = rng != nullptr && options_.depth_noise > 0.0;
  // Pixel (u, v) draws noise_table_[RowNoise(v) + u]: contiguous per row.
  const uint32_t row_span = kNoiseMask + 1 - static_cast<uint32_t>(width);
  // Each row's start in the noise table, once per frame: pass 3 reads it
  // for every pixel of every person.
  row_noise_.resize(height);
  for (int v = 0; v < height; ++v) {
    row_noise_[v] = (offset + static_cast<uint32_t>(v) * 7919u) % row_span;
  }
  const Eigen::Vector2d origin = pose.head<2>();
  const Eigen::Vector2d forward(std::cos(pose.z()), std::sin(pose.z()));
  const Eigen::Vector2d right(forward.y(), -forward.x());

  silhouettes_.assign(bodies.size(), Silhouette{width, -1, height, -1, 0, 0});
  // Rows [v0, v1] that see heights [bottom, top] at depth z, clipped.
  auto rows = [&](double z, double bottom, double top, int* v0, int* v1) {
    *v0 = std::max(0, static_cast<int>(std::ceil(cy + (z_cam - top) * fy / z)));
    *v1 = std::min(height - 1,
                   static_cast<int>(std::floor(cy + (z_cam - bottom) * fy / z)));
    return *v1 >= *v0;
  };

  // Pass 1, per column: the wall's rows and depth (walls and people are
  // vertical, so one ray per column gives the depth of the whole column)
  // and the people in front of the wall.
  wall_v0_.resize(width);
  wall_v1_.resize(width);
  wall_z_.resize(width);
  wall_sigma_.resize(width);
  column_people_.clear();
  column_start_.resize(width + 1);
  for (int u = 0; u < width; ++u) {
    const double a = column_a_[u];
    const double norm = std::sqrt(1.0 + a * a);
    const Eigen::Vector2d dir = (forward + a * right) / norm;
    // Distance along the ray over the depth along the optical axis is norm.
    const double z_world = world.RayCast(origin, dir, options_.max_depth * norm) / norm;
    int v0 = 0;
    int v1 = -1;
    if (!(z_world >= options_.min_depth && z_world <= options_.max_depth &&
          rows(z_world, 0.0, wall_height, &v0, &v1))) {
      v0 = 0;
      v1 = -1;
    }
    const bool has_wall = v1 >= v0;
    wall_v0_[u] = v0;
    wall_v1_[u] = v1;
    wall_z_[u] = has_wall ? static_cast<float>(z_world) : 0.0f;
    wall_sigma_[u] = has_wall && noisy
                         ? static_cast<float>(options_.depth_noise * z_world * z_world)
                         : 0.0f;
    column_start_[u] = static_cast<int>(column_people_.size());
    for (size_t k = 0; k < bodies.size(); ++k) {
      const Body& body = bodies[k];
      const double t = RayCircle(origin, dir, body.position, body.radius);
      if (!std::isfinite(t) || t <= 0.0) continue;
      const double z = t / norm;
      if (z > options_.max_depth) continue;
      if (z >= options_.min_depth && rows(z, 0.0, body.height, &v0, &v1)) {
        silhouettes_[k].unoccluded += v1 - v0 + 1;
      }
      if (z < z_world) column_people_.push_back({z, static_cast<int>(k)});
    }
  }
  column_start_[width] = static_cast<int>(column_people_.size());

  // Pass 2, row by row (cache-friendly): walls or nothing.
  const float nan = kNaN;
  uint32_t nan_bits;
  std::memcpy(&nan_bits, &nan, sizeof(nan_bits));
  const int* __restrict first = wall_v0_.data();
  const int* __restrict last = wall_v1_.data();
  const float* __restrict wall_z = wall_z_.data();
  const float* __restrict wall_sigma = wall_sigma_.data();
  for (int v = 0; v < height; ++v) {
    float* __restrict row = frame->depth.ptr<float>(v);
    const float* __restrict noise = noise_table_.data() + row_noise_[v];
    // Branch-free bit select so that it vectorises.
    for (int u = 0; u < width; ++u) {
      const uint32_t wall = static_cast<uint32_t>(v >= first[u]) &
                            static_cast<uint32_t>(v <= last[u]);
      const float value = wall_z[u] + wall_sigma[u] * noise[u];
      uint32_t bits;
      std::memcpy(&bits, &value, sizeof(bits));
      const uint32_t mask = 0u - wall;
      bits = (bits & mask) | (nan_bits & ~mask);
      std::memcpy(row + u, &bits, sizeof(bits));
    }
  }

  // Pass 3, the columns with people, nearest first: each paints only the
  // rows no nearer one covers, so every pixel is written once and what
  // each person paints is what stays visible of it.
  for (int u = 0; u < width; ++u) {
    const int begin = column_start_[u];
    const int end = column_start_[u + 1];
    if (begin == end) continue;
    std::sort(column_people_.begin() + begin, column_people_.begin() + end,
              [](const Candidate& l, const Candidate& r) { return l.z < r.z; });
    covered_.clear();
    int v0 = 0;
    int v1 = 0;
    for (int i = begin; i < end; ++i) {
      const Candidate& c = column_people_[i];
      if (!rows(c.z, 0.0, bodies[c.body].height, &v0, &v1)) continue;
      // Too near for a valid depth: it hides what is behind, no more.
      const bool valid = c.z >= options_.min_depth;
      const float z = static_cast<float>(c.z);
      const float sigma =
          noisy ? static_cast<float>(options_.depth_noise * c.z * c.z) : 0.0f;
      Silhouette& sil = silhouettes_[c.body];
      // The uncovered pieces of [v0, v1]: covered_ is sorted and disjoint.
      int from = v0;
      auto paint = [&](int a, int b) {
        if (b < a) return;
        for (int v = a; v <= b; ++v) {
          frame->depth.ptr<float>(v)[u] =
              valid ? z + sigma * noise_table_[row_noise_[v] + u] : nan;
        }
        if (!valid) return;
        sil.u_min = std::min(sil.u_min, u);
        sil.u_max = std::max(sil.u_max, u);
        sil.v_min = std::min(sil.v_min, a);
        sil.v_max = std::max(sil.v_max, b);
        sil.visible += b - a + 1;
      };
      for (const auto& [lo, hi] : covered_) {
        if (hi < from) continue;
        if (lo > v1) break;
        paint(from, std::min(v1, lo - 1));
        from = std::max(from, hi + 1);
        if (from > v1) break;
      }
      paint(from, v1);
      // Merge [v0, v1] into covered_.
      auto it = std::lower_bound(
          covered_.begin(), covered_.end(), v0,
          [](const std::pair<int, int>& r, int v) { return r.second + 1 < v; });
      int lo = v0;
      int hi = v1;
      auto last = it;
      while (last != covered_.end() && last->first <= v1 + 1) {
        lo = std::min(lo, last->first);
        hi = std::max(hi, last->second);
        ++last;
      }
      it = covered_.erase(it, last);
      covered_.insert(it, {lo, hi});
    }
  }

  // The person detector.
  std::normal_distribution<double> box_noise(0.0, options_.box_noise_px);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (size_t k = 0; k < bodies.size(); ++k) {
    const Silhouette& s = silhouettes_[k];
    if (s.visible < options_.min_box_pixels || s.unoccluded <= 0) continue;
    frame->visible_ids.push_back(bodies[k].id);
    const double fraction = static_cast<double>(s.visible) / s.unoccluded;
    if (fraction < options_.min_visible_fraction) continue;
    if (rng != nullptr && options_.miss_probability > 0.0 &&
        uniform(*rng) < options_.miss_probability) {
      continue;
    }
    BoundingBox box;
    box.x_min = s.u_min;
    box.x_max = s.u_max;
    box.y_min = s.v_min;
    box.y_max = s.v_max;
    if (rng != nullptr && options_.box_noise_px > 0.0) {
      box.x_min += box_noise(*rng);
      box.x_max += box_noise(*rng);
      box.y_min += box_noise(*rng);
      box.y_max += box_noise(*rng);
    }
    box.x_min = std::clamp(box.x_min, 0.0, width - 1.0);
    box.x_max = std::clamp(box.x_max, box.x_min, width - 1.0);
    box.y_min = std::clamp(box.y_min, 0.0, height - 1.0);
    box.y_max = std::clamp(box.y_max, box.y_min, height - 1.0);
    box.person_id = bodies[k].id;
    box.visible_fraction = fraction;
    box.truncated = s.u_min == 0 || s.u_max == width - 1;
    frame->boxes.push_back(box);
  }
  if (rng != nullptr && options_.false_positive_rate > 0.0) {
    std::poisson_distribution<int> count(options_.false_positive_rate);
    const int n = count(*rng);
    for (int i = 0; i < n; ++i) {
      BoundingBox box;
      const double w = 20.0 + 100.0 * uniform(*rng);
      const double h = 60.0 + 240.0 * uniform(*rng);
      box.x_min = uniform(*rng) * std::max(1.0, width - w);
      box.y_min = uniform(*rng) * std::max(1.0, height - h);
      box.x_max = std::min(width - 1.0, box.x_min + w);
      box.y_max = std::min(height - 1.0, box.y_min + h);
      box.person_id = -1;
      box.visible_fraction = 0.0;
      box.truncated = box.x_min <= 0.0 || box.x_max >= width - 1.0;
      frame->boxes.push_back(box);
    }
  }
}

}  // namespace sim
}  // namespace mpteb
