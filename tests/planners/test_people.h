#ifndef MPTEB_TESTS_PLANNERS_TEST_PEOPLE_H_
#define MPTEB_TESTS_PLANNERS_TEST_PEOPLE_H_

// People and the robot shared by the planners' tests.

#include "edges/robot_footprint.h"
#include "planners/planner.h"
#include "planners/teb_config.h"

namespace mpteb {

// A person at constant velocity without predicted samples (the
// planners' constant-velocity fallback).
inline PredictedPerson ConstantVelocityPerson(int id, Eigen::Vector2d position,
                                              Eigen::Vector2d velocity) {
  PredictedPerson p;
  p.id = id;
  p.position = position;
  p.velocity = velocity;
  return p;
}

// A person predicted at constant velocity, as samples (so the edges use
// the time-indexed path, not the constant-velocity fallback).
inline PredictedPerson Walker(int id, Eigen::Vector2d position,
                              Eigen::Vector2d velocity) {
  PredictedPerson p = ConstantVelocityPerson(id, position, velocity);
  for (int j = 1; j <= 12; ++j) {
    p.times.push_back(0.4 * j);
  }
  std::vector<Eigen::Vector2d> sample;
  for (double t : p.times) sample.push_back(position + velocity * t);
  p.samples = {sample};
  p.weights = {1.0};
  return p;
}

// Table 1's robot: 1 m/s, 0.5 rad/s, a 0.2 m disc.
inline TebConfig Robot() {
  TebConfig c;
  c.max_vel_x = 1.0;
  c.max_vel_theta = 0.5;
  c.footprint = RobotFootprint::Circular(0.2);
  return c;
}

}  // namespace mpteb

#endif  // MPTEB_TESTS_PLANNERS_TEST_PEOPLE_H_
