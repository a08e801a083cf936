#include "planners/timed_elastic_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/geometry.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

Pose2d Average(const Pose2d& a, const Pose2d& b) {
  return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y),
          NormalizeAngle(a.theta + 0.5 * NormalizeAngle(b.theta - a.theta))};
}

Pose2d ToPose(const VertexPose* v) { return {v->x(), v->y(), v->theta()}; }

}  // namespace

TimedElasticBand::TimedElasticBand(double min_dt) : min_dt_(min_dt) {}

void TimedElasticBand::Clear() {
  graph_.Clear();
  poses_.clear();
  dts_.clear();
}

VertexPose* TimedElasticBand::NewPose(const Pose2d& pose) {
  return graph_.AddVertex<VertexPose>(pose.x, pose.y, pose.theta);
}

VertexTimeDiff* TimedElasticBand::NewTimeDiff(double dt) {
  return graph_.AddVertex<VertexTimeDiff>(std::max(dt, min_dt_), min_dt_);
}

void TimedElasticBand::InsertPose(int index, const Pose2d& pose) {
  poses_.insert(poses_.begin() + index, NewPose(pose));
}

void TimedElasticBand::InsertTimeDiff(int index, double dt) {
  dts_.insert(dts_.begin() + index, NewTimeDiff(dt));
}

void TimedElasticBand::ErasePose(int index) {
  CHECK_EQ(graph_.NumEdges(), 0);
  graph_.RemoveVertex(poses_[index]);
  poses_.erase(poses_.begin() + index);
}

void TimedElasticBand::EraseTimeDiff(int index) {
  CHECK_EQ(graph_.NumEdges(), 0);
  graph_.RemoveVertex(dts_[index]);
  dts_.erase(dts_.begin() + index);
}

void TimedElasticBand::InitStraight(const Pose2d& start, const Pose2d& goal,
                                    double max_vel_x, int min_samples,
                                    bool backwards) {
  CHECK_GT(max_vel_x, 0.0);
  CHECK_GE(min_samples, 2);
  Clear();
  const Eigen::Vector2d to_goal = goal.position() - start.position();
  double heading = to_goal.norm() > 1e-9 ? std::atan2(to_goal.y(), to_goal.x())
                                         : start.theta;
  if (backwards &&
      to_goal.dot(Eigen::Vector2d(std::cos(start.theta),
                                  std::sin(start.theta))) < 0.0) {
    heading = NormalizeAngle(heading + M_PI);
  }
  const int n = std::max(min_samples, 2);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    Pose2d p{start.x + s * to_goal.x(), start.y + s * to_goal.y(), heading};
    if (i == 0) p = start;
    if (i == n - 1) p = goal;
    poses_.push_back(NewPose(p));
  }
  // Time each interval at max_vel_x; a pure rotation gets the time it takes
  // at max_vel_theta = max_vel_x rad/s as a first guess.
  const double step = to_goal.norm() / (n - 1);
  for (int i = 0; i + 1 < n; ++i) {
    dts_.push_back(NewTimeDiff(std::max(step / max_vel_x, 0.1)));
  }
  poses_.front()->set_fixed(true);
  poses_.back()->set_fixed(true);
}

void TimedElasticBand::InitFromPath(const std::vector<Pose2d>& path,
                                    double max_vel_x, int min_samples,
                                    bool overwrite_orientation) {
  CHECK_GE(path.size(), 2u);
  CHECK_GT(max_vel_x, 0.0);
  Clear();
  for (size_t i = 0; i < path.size(); ++i) {
    Pose2d p = path[i];
    if (overwrite_orientation && i > 0 && i + 1 < path.size()) {
      const Eigen::Vector2d d = path[i + 1].position() - path[i].position();
      if (d.norm() > 1e-9) p.theta = std::atan2(d.y(), d.x());
    }
    poses_.push_back(NewPose(p));
  }
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1].position() - path[i].position()).norm();
    dts_.push_back(NewTimeDiff(std::max(length / max_vel_x, 0.1)));
  }
  // Too few poses: insert midpoints in the longest intervals.
  while (NumPoses() < min_samples) {
    int longest = 0;
    for (int i = 1; i < NumTimeDiffs(); ++i) {
      if (dts_[i]->dt() > dts_[longest]->dt()) longest = i;
    }
    const double half = 0.5 * dts_[longest]->dt();
    dts_[longest]->set_dt(std::max(half, min_dt_));
    InsertPose(longest + 1,
               Average(ToPose(poses_[longest]), ToPose(poses_[longest + 1])));
    InsertTimeDiff(longest + 1, half);
  }
  poses_.front()->set_fixed(true);
  poses_.back()->set_fixed(true);
}

int TimedElasticBand::TurnOnTheSpotFirst(double max_vel_theta) {
  CHECK_GT(max_vel_theta, 0.0);
  CHECK_EQ(graph_.NumEdges(), 0) << "clear the edges before inserting poses";
  if (NumPoses() < 2) return 0;
  const Pose2d start = ToPose(poses_[0]);
  const Eigen::Vector2d d = poses_[1]->position() - start.position();
  if (d.norm() < 1e-6) return 0;
  const double turn = NormalizeAngle(std::atan2(d.y(), d.x()) - start.theta);
  if (std::abs(turn) <= 0.5 * M_PI) return 0;
  const double kMaxStep = 0.5;  // rad between inserted headings
  const int steps = static_cast<int>(std::ceil(std::abs(turn) / kMaxStep));
  const double step = turn / steps;
  for (int k = 1; k <= steps; ++k) {
    InsertPose(k, {start.x, start.y, NormalizeAngle(start.theta + k * step)});
    InsertTimeDiff(k - 1, std::abs(step) / max_vel_theta);
  }
  return steps;
}

void TimedElasticBand::AutoResize(double dt_ref, double dt_hysteresis,
                                  int min_samples, int max_samples) {
  CHECK_EQ(graph_.NumEdges(), 0) << "clear the edges before resizing";
  bool modified = true;
  for (int rep = 0; rep < 100 && modified; ++rep) {
    modified = false;
    for (int i = 0; i < NumTimeDiffs(); ++i) {
      const double dt = dts_[i]->dt();
      if (dt > dt_ref + dt_hysteresis && NumTimeDiffs() < max_samples) {
        const double half = 0.5 * dt;
        dts_[i]->set_dt(std::max(half, min_dt_));
        InsertPose(i + 1, Average(ToPose(poses_[i]), ToPose(poses_[i + 1])));
        InsertTimeDiff(i + 1, half);
        ++i;  // skip the new interval
        modified = true;
      } else if (dt < dt_ref - dt_hysteresis && NumTimeDiffs() > min_samples) {
        if (i < NumTimeDiffs() - 1) {
          dts_[i + 1]->set_dt(dts_[i + 1]->dt() + dt);
          EraseTimeDiff(i);
          ErasePose(i + 1);
        } else {
          // The last interval: give its time to the one before and drop the
          // pose before the goal.
          dts_[i - 1]->set_dt(dts_[i - 1]->dt() + dt);
          EraseTimeDiff(i);
          ErasePose(i);
        }
        modified = true;
      }
    }
  }
}

void TimedElasticBand::UpdateAndPrune(const Pose2d& start, const Pose2d& goal,
                                      int min_samples) {
  CHECK(!IsEmpty());
  CHECK_EQ(graph_.NumEdges(), 0);
  // Look for the closest pose among the first few only: the band may pass
  // near the start again later.
  const int lookahead = std::min(NumPoses() - min_samples, 10);
  int closest = 0;
  double best = (poses_[0]->position() - start.position()).squaredNorm();
  for (int i = 1; i <= lookahead; ++i) {
    const double d = (poses_[i]->position() - start.position()).squaredNorm();
    if (d < best) {
      best = d;
      closest = i;
    }
  }
  for (int k = 0; k < closest; ++k) {
    // Remove pose 1.. so that pose 0 (re-set below) stays.
    ErasePose(1);
    EraseTimeDiff(0);
  }
  poses_.front()->Set(start.x, start.y, start.theta);
  poses_.back()->Set(goal.x, goal.y, goal.theta);
  poses_.front()->set_fixed(true);
  poses_.back()->set_fixed(true);
}

double TimedElasticBand::TimeAt(int i) const {
  CHECK_GE(i, 0);
  CHECK_LT(i, NumPoses());
  double t = 0.0;
  for (int k = 0; k < i; ++k) t += dts_[k]->dt();
  return t;
}

double TimedElasticBand::Duration() const {
  double t = 0.0;
  for (const VertexTimeDiff* dt : dts_) t += dt->dt();
  return t;
}

int TimedElasticBand::ClosestPose(const Eigen::Vector2d& point) const {
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < NumPoses(); ++i) {
    const double d = (poses_[i]->position() - point).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

}  // namespace mpteb
