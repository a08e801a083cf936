#ifndef MPTEB_PLANNERS_GIVE_WAY_H_
#define MPTEB_PLANNERS_GIVE_WAY_H_

#include <optional>
#include <set>
#include <vector>

#include "Eigen/Core"
#include "framework/obstacles.h"
#include "planners/planner.h"
#include "framework/polyline.h"

namespace mpteb {

// Giving way in a narrow passage: the paper's rule for corridors ("move
// closer to the curb on the right-of-way and avoid people coming from the
// opposite direction") as a behaviour above the band.  In a passage too
// narrow for the robot and a person to pass at the planner's clearances,
// the band alone waits in the middle (paper/README.md, "Why" point 2: it
// brakes when the person comes into range and keeps putting off the move
// to the side).  So, when a person comes the other way through the same
// such passage (narrow all the way from the robot to them, along the
// global plan), the robot drives to a spot on its priority side ahead and
// waits there until the person has passed.  And at a bottleneck (a
// doorway: narrow for at most 1 m along the plan, the robot in the open
// with no wall within half the width needed): when the person is beyond
// it, the robot waits 1 m short of its mouth on its priority side, then
// goes through it along the plan (Via).  Not handled: a long passage
// ahead of a robot in the open (a corridor off a hall): the person may
// come out of it a way the robot does not go.
struct GiveWayParams {
  int side = 1;  // +1: the robot keeps right, -1: left
  // People farther than this (centre to centre, m) do not trigger it.
  double range = 8.0;
  // A passage is narrow below this free width (m, wall to wall across the
  // global plan).  Negative: per person, the width in which the robot and
  // the person pass each other with both keeping wall_clearance from their
  // walls and min_human_dist between them: 2 (robot_radius +
  // wall_clearance) + min_human_dist + 2 person radius (2.5 m for Table
  // 1's robot and people).
  double width = -1.0;
  // The spot lies up to this far along the global plan from the robot
  // (m), at most up to 2 m short of the person, and short of where the
  // passage narrows further (a doorway).  Far enough for a robot at speed
  // to get sideways: at 1 m it backs up in the middle instead.
  double advance = 3.0;
  // A person is oncoming when walking faster than min_speed (m/s) within
  // oncoming_angle_deg of straight against the plan's direction.
  double min_speed = 0.2;
  double oncoming_angle_deg = 60.0;
  // The robot: circumscribed radius (m) and its clearance from walls at
  // the spot (teb's min_obstacle_dist).
  double robot_radius = 0.2;
  double wall_clearance = 0.5;
  // MP-TEB's surface-to-surface clearance from people (m).
  double min_human_dist = 0.5;
  // The robot waits until the person is this far (m) behind it along the
  // plan (as it was when the spot was chosen), or has been missing or not
  // oncoming for `lost_calls` calls in a row.
  double passed_behind = 0.5;
  int lost_calls = 10;
};

// How far (m) a disc of radius `clearance` centred at `from` can move along
// the unit vector `direction` before it touches a static obstacle, in steps
// of 2 cm, at most `max`.  0 when it touches one at `from` already.
// Dynamic obstacles are ignored.
double FreeRoom(const Obstacles& obstacles, const Eigen::Vector2d& from,
                const Eigen::Vector2d& direction, double clearance, double max);

// The state of giving way, kept across planning calls (one per robot).
class GiveWay {
 public:
  explicit GiveWay(const GiveWayParams& params);

  // The spot to drive to and wait at instead of the request's goal, or
  // nothing (follow the goal).  A spot, once chosen, stays until the
  // person given way to has passed; each person is given way to once.
  std::optional<Pose2d> Update(const PlanRequest& request);
  // After giving way at a bottleneck (a doorway): points on the plan just
  // short of its mouth and just beyond its far end, each until the robot
  // has passed it, for the band to go through the bottleneck along the plan
  // and not from the side, where a band can straddle the wall beside the
  // opening; nothing while waiting or otherwise.
  std::vector<Eigen::Vector2d> Via(const PlanRequest& request);
  // Forgets everything (a new episode).
  void Reset();

  // The person given way to (their id; the id of an untracked person may
  // be -1), or nothing.
  std::optional<int> person() const { return person_; }

 private:
  // The global plan from the robot's position on, as a polyline (the
  // straight line to the goal without one).
  std::vector<Eigen::Vector2d> PlanAhead(const PlanRequest& request) const;
  std::optional<Pose2d> Trigger(const PlanRequest& request);
  // Walking faster than min_speed within oncoming_angle_deg of -direction.
  bool Oncoming(const PredictedPerson& person,
                const Eigen::Vector2d& direction) const;

  GiveWayParams params_;
  std::optional<int> person_;
  Pose2d spot_;
  std::vector<Eigen::Vector2d> path_;  // the plan ahead when it was chosen
  int lost_ = 0;
  std::set<int> done_;
  // The bottleneck's via points, with their arc lengths along path_.
  struct ViaPoint {
    Eigen::Vector2d position;
    double s = 0.0;
  };
  std::vector<ViaPoint> via_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_GIVE_WAY_H_
