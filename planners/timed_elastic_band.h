#ifndef MPTEB_PLANNERS_TIMED_ELASTIC_BAND_H_
#define MPTEB_PLANNERS_TIMED_ELASTIC_BAND_H_

#include <vector>

#include "framework/graph.h"
#include "planners/planner.h"
#include "vertices/vertex_pose.h"
#include "vertices/vertex_time_diff.h"

namespace mpteb {

// The band: poses s_0..s_n and time intervals dT_0..dT_{n-1}, dT_i between
// s_i and s_{i+1}, owned as vertices of a Graph so the planner can add edges
// around them.  The first and last poses are fixed.  Resizing (teb's
// autoResize) and pruning need the graph's edges cleared first.
class TimedElasticBand {
 public:
  explicit TimedElasticBand(double min_dt = VertexTimeDiff::kDefaultMinDt);

  Graph* graph() { return &graph_; }
  int NumPoses() const { return static_cast<int>(poses_.size()); }
  int NumTimeDiffs() const { return static_cast<int>(dts_.size()); }
  bool IsEmpty() const { return poses_.empty(); }
  VertexPose* pose(int i) const { return poses_.at(i); }
  VertexTimeDiff* time_diff(int i) const { return dts_.at(i); }
  const std::vector<VertexPose*>& poses() const { return poses_; }
  const std::vector<VertexTimeDiff*>& time_diffs() const { return dts_; }

  void Clear();
  // Straight line from start to goal, as teb's initTrajectoryToGoal with
  // diststep 0: min_samples poses (goal and start included), each interval
  // timed at max_vel_x.  Headings point at the goal (or away from it when
  // `backwards` and the goal lies behind the start).
  void InitStraight(const Pose2d& start, const Pose2d& goal, double max_vel_x,
                    int min_samples, bool backwards);
  // Along a global plan; headings from the plan, or along the path when
  // `overwrite_orientation`.
  void InitFromPath(const std::vector<Pose2d>& path, double max_vel_x,
                    int min_samples, bool overwrite_orientation);

  // A band whose first segment leaves more than 90 degrees from the start
  // heading starts with a turn on the spot instead: poses at the start
  // position whose headings step (at most 0.5 rad apart, each interval timed
  // at max_vel_theta) from the start heading to the segment's direction.
  // Without them the solver, starting from a start pose that faces away from
  // the band, settles for reversing along the path (a local minimum that
  // warm starts keep).  Returns the number of poses inserted.  Call after
  // InitStraight or InitFromPath.
  int TurnOnTheSpotFirst(double max_vel_theta);

  // teb's autoResize: splits intervals longer than dt_ref + hysteresis and
  // merges those shorter than dt_ref - hysteresis, within [min, max]
  // samples, until nothing changes.
  void AutoResize(double dt_ref, double dt_hysteresis, int min_samples,
                  int max_samples);

  // Warm start (teb's updateAndPruneTEB): drops the poses the robot has
  // passed (closest to `start` among the first few), then moves the first
  // pose to `start` and the last to `goal`.
  void UpdateAndPrune(const Pose2d& start, const Pose2d& goal,
                      int min_samples);

  // Time of pose i from the band's start: sum of dT_0..dT_{i-1}.
  double TimeAt(int i) const;
  double Duration() const;
  // Index of the pose closest to `point`.
  int ClosestPose(const Eigen::Vector2d& point) const;

 private:
  VertexPose* NewPose(const Pose2d& pose);
  VertexTimeDiff* NewTimeDiff(double dt);
  void InsertPose(int index, const Pose2d& pose);
  void InsertTimeDiff(int index, double dt);
  void ErasePose(int index);
  void EraseTimeDiff(int index);

  double min_dt_;
  Graph graph_;
  std::vector<VertexPose*> poses_;
  std::vector<VertexTimeDiff*> dts_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_TIMED_ELASTIC_BAND_H_
