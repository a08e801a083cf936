#ifndef MPTEB_PLANNERS_BAND_CHECKS_H_
#define MPTEB_PLANNERS_BAND_CHECKS_H_

// Checks and read-outs of a band shared by the TEB-based planners.

#include <string>
#include <vector>

#include "edges/robot_footprint.h"
#include "framework/obstacles.h"
#include "planners/planner.h"
#include "planners/teb_config.h"
#include "planners/timed_elastic_band.h"

namespace mpteb {

// An empty string when the request is usable, else why not (non-finite
// numbers, an obstacle with a bad shape).
std::string ValidateRequest(const PlanRequest& request);

// Smallest clearance between the footprint swept along the band (poses
// interpolated linearly between band poses) and the obstacles (dynamic ones
// at the band's time).  Exactly 0 when they touch anywhere along the way,
// not only at samples; the reported minimum is sampled at least every
// `resolution` metres.  +infinity without obstacles.  With max_poses > 0
// only the band up to pose max_poses - 1 is checked.
double MinClearance(const TimedElasticBand& band,
                    const RobotFootprint& footprint,
                    const Obstacles& obstacles, double resolution = 0.05,
                    int max_poses = 0);

// The collision check a TEB planner applies before commanding a band:
// static obstacles along the whole band, moving ones (people, whose
// predictions grow uncertain) only over the first
// config.feasibility_check_no_poses poses, as teb's feasibility check.
double BandCheckClearance(const TimedElasticBand& band, const TebConfig& config,
                          const Obstacles& obstacles);

// The band as time-stamped samples with the velocities of each segment
// (the last sample gets zero velocity).
std::vector<TrajectoryPoint> BandTrajectory(const TimedElasticBand& band);

// Stretches band intervals so that the band keeps the velocity and
// acceleration limits exactly: the solver's penalties are soft and leave
// violations (teb_local_planner's bands exceed max_vel_x by 20-40% on the
// standard scene).  Each dT_i grows to at least |ds_i| / v_max and
// |dtheta_i| / omega_max; then passes over consecutive segments stretch
// the faster one of each pair until the linear and angular accelerations
// keep the limits (the band's start velocity counts as a segment).  Only
// time changes, never the path, so clearance is unaffected.  Returns the
// number of intervals changed.
int RetimeBand(const TebConfig& config, double start_v, double start_omega,
               TimedElasticBand* band);

// How far the band drives backwards: the summed lengths of the segments
// whose displacement points against the heading of their first pose (the
// sign RetimeBand and the velocity edge use), in m.
double BackwardLength(const TimedElasticBand& band);

// TebConfig::detour_recovery's rule, shared by teb and hteb: true when the
// warm band (before a cycle's optimisation) should meet a band started
// cold, i.e. the recovery is on and the band drives backwards over more
// than detour_recovery_length.
bool DetourRecoveryDue(const TebConfig& config, const TimedElasticBand& band);

// (v, omega) of the band's first segment, as teb's getVelocityCommand, then
// saturated to the limits: always finite.
void FirstSegmentCommand(const TimedElasticBand& band,
                         const TebConfig& config, double* v, double* omega);

// mpteb's stall recovery (TebConfig::stall_*): counts calls in a row in
// which the robot itself does not move although the goal is not reached;
// Update() returns true when the planner should drop its band(s) and start
// cold (then the count restarts).
class StallDetector {
 public:
  bool Update(const TebConfig& config, const PlanRequest& request,
              PlanStatus status);
  void Clear() { calls_ = 0; }
  int resets() const { return resets_; }

 private:
  int calls_ = 0;
  int resets_ = 0;
};

// teb's oscillation detector: over the last commands, the mean normalised
// linear and angular velocities are both small while omega changes sign
// more than once.
class OscillationDetector {
 public:
  explicit OscillationDetector(int capacity = 10) : capacity_(capacity) {}
  void Add(double v_normalised, double omega_normalised);
  bool Detect(double v_eps, double omega_eps) const;
  void Clear();

 private:
  int capacity_;
  std::vector<double> v_;
  std::vector<double> omega_;
};

}  // namespace mpteb

#endif  // MPTEB_PLANNERS_BAND_CHECKS_H_
