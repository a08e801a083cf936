#include "sim/people.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "agents/social_force.h"
#include "glog/logging.h"

namespace mpteb {
namespace sim {
// Where a person is going: the stops (start, then waypoints), the one
// targeted and the planned route to it.
struct Crowd::Navigation {
  std::vector<Eigen::Vector2d> stops;
  int target = 1;
  int direction = 1;  // kReverse walks the stops backwards with -1
  std::vector<Eigen::Vector2d> route;  // route[0] is the leg's start
  size_t route_index = 1;              // next route point to reach
  std::vector<int> group_members;      // indices, without self
};

namespace {

PeopleOptions SocialForceOnly(const SocialForceParams& params) {
  PeopleOptions options;
  options.social_force = params;
  return options;
}

}  // namespace

Crowd::Crowd(const World* world, std::vector<PersonSpec> specs,
             const SocialForceParams& params, uint64_t population_seed,
             uint64_t behaviour_seed)
    : Crowd(world, std::move(specs), SocialForceOnly(params), population_seed,
            behaviour_seed) {}

Crowd::Crowd(const World* world, std::vector<PersonSpec> specs,
             const PeopleOptions& options, uint64_t population_seed,
             uint64_t behaviour_seed)
    : world_(world), specs_(std::move(specs)), params_(options.social_force),
      model_(options.model), orca_(options.orca),
      behaviour_rng_(behaviour_seed) {
  CHECK(world_ != nullptr);
  CHECK_GT(params_.tau, 0.0);
  std::mt19937_64 population_rng(population_seed);
  std::normal_distribution<double> speed(params_.desired_speed_mean,
                                         params_.desired_speed_std);
  Bounds bounds = world_->bounds();
  people_.resize(specs_.size());
  navigation_.resize(specs_.size());
  std::map<int, std::vector<int>> groups;
  for (size_t i = 0; i < specs_.size(); ++i) {
    const PersonSpec& s = specs_[i];
    Person& p = people_[i];
    p.id = s.id;
    p.position = s.start;
    p.radius = s.radius;
    p.height = s.height;
    p.group = s.group;
    p.react_to_robot =
        s.react_to_robot < 0 ? params_.react_to_robot : s.react_to_robot == 1;
    // Always draw, so that one person's explicit speed does not shift the
    // others' samples.
    const double sampled = std::clamp(speed(population_rng),
                                      params_.desired_speed_min,
                                      params_.desired_speed_max);
    const double fallback =
        model_ == PeopleModel::kOrca ? orca_.preferred_speed : sampled;
    p.desired_speed = s.desired_speed >= 0.0 ? s.desired_speed : fallback;
    if (s.replay != nullptr) {
      s.replay->StateAt(0.0, &p.position, &p.velocity, &p.active);
    }
    Navigation& nav = navigation_[i];
    nav.stops.push_back(s.start);
    for (const Eigen::Vector2d& w : s.waypoints) nav.stops.push_back(w);
    for (const Eigen::Vector2d& w : nav.stops) bounds.Extend(w);
    if (s.group >= 0) groups[s.group].push_back(static_cast<int>(i));
  }
  for (const auto& [group, members] : groups) {
    for (int i : members) {
      for (int j : members) {
        if (i != j) navigation_[i].group_members.push_back(j);
      }
    }
  }
  if (params_.plan_routes && !world_->obstacles().empty() && !bounds.Empty()) {
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(2.0);
    Bounds padded;
    padded.Extend(bounds.min - pad);
    padded.Extend(bounds.max + pad);
    planner_ = std::make_unique<RoutePlanner>(*world_, padded,
                                              params_.route_resolution);
  }
  for (size_t i = 0; i < people_.size(); ++i) {
    Navigation& nav = navigation_[i];
    if (nav.stops.size() < 2) {
      people_[i].arrived = true;
      continue;
    }
    nav.target = 1;
    StartLeg(static_cast<int>(i));
  }
  forces_.resize(people_.size());
  if (model_ == PeopleModel::kOrca) {
    orca_obstacles_ = std::make_unique<agents::OrcaObstacles>(world_->obstacles());
  }
}

Crowd::~Crowd() = default;

void Crowd::StartLeg(int i) {
  Navigation& nav = navigation_[i];
  const Person& p = people_[i];
  const Eigen::Vector2d goal = nav.stops[nav.target];
  if (planner_ != nullptr) {
    planner_->Plan(p.position, goal, p.radius,
                   p.radius + params_.route_clearance, &nav.route);
  } else {
    nav.route = {p.position, goal};
  }
  nav.route_index = 1;
}

void Crowd::Replan() {
  if (model_ == PeopleModel::kOrca) {
    orca_obstacles_ = std::make_unique<agents::OrcaObstacles>(world_->obstacles());
  }
  if (planner_ != nullptr) {
    // Doors change the grid; rebuild it over the same area.
    Bounds bounds = world_->bounds();
    for (const Navigation& nav : navigation_) {
      for (const Eigen::Vector2d& w : nav.stops) bounds.Extend(w);
    }
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(2.0);
    Bounds padded;
    padded.Extend(bounds.min - pad);
    padded.Extend(bounds.max + pad);
    planner_ = std::make_unique<RoutePlanner>(*world_, padded,
                                              params_.route_resolution);
  }
  for (size_t i = 0; i < people_.size(); ++i) {
    if (!people_[i].arrived) StartLeg(static_cast<int>(i));
  }
}

std::vector<Eigen::Vector2d> Crowd::Route(int i) const {
  CHECK_GE(i, 0);
  CHECK_LT(i, static_cast<int>(people_.size()));
  const Navigation& nav = navigation_[i];
  if (people_[i].arrived) return {};
  return std::vector<Eigen::Vector2d>(nav.route.begin() + nav.route_index,
                                      nav.route.end());
}

Eigen::Vector2d Crowd::DesiredDirection(int i) {
  Navigation& nav = navigation_[i];
  Person& p = people_[i];
  const PersonSpec& spec = specs_[i];
  // Advance along the route: intermediate points count when near, or when
  // passed with the next one in sight (so a push off the route does not make
  // the person walk back to a corner).
  while (nav.route_index + 1 < nav.route.size()) {
    const Eigen::Vector2d& here = nav.route[nav.route_index];
    const Eigen::Vector2d& next = nav.route[nav.route_index + 1];
    const bool near = (p.position - here).norm() < std::max(0.5, params_.goal_tolerance);
    const bool passed = (p.position - here).dot(next - here) > 0.0 &&
                        world_->LineOfSight(p.position, next);
    if (!near && !passed) break;
    ++nav.route_index;
  }
  const Eigen::Vector2d goal = nav.route.back();
  if ((p.position - goal).norm() < params_.goal_tolerance) {
    const int last = static_cast<int>(nav.stops.size()) - 1;
    if (nav.target == last && nav.direction > 0) {
      switch (spec.at_end) {
        case EndBehaviour::kStop:
          p.arrived = true;
          return Eigen::Vector2d::Zero();
        case EndBehaviour::kLoop:
          nav.target = 0;
          break;
        case EndBehaviour::kReverse:
          nav.direction = -1;
          nav.target = last - 1;
          break;
      }
    } else if (nav.direction < 0 && nav.target == 0) {
      nav.direction = 1;
      nav.target = 1;
    } else if (spec.at_end == EndBehaviour::kLoop && nav.target == 0) {
      nav.target = 1;
    } else {
      nav.target += nav.direction;
    }
    StartLeg(i);
  }
  const Eigen::Vector2d d = nav.route[nav.route_index] - p.position;
  const double n = d.norm();
  return n > 1e-9 ? Eigen::Vector2d(d / n) : Eigen::Vector2d::Zero();
}

Eigen::Vector2d Crowd::Interaction(const Person& self,
                                   const Eigen::Vector2d& heading,
                                   const Eigen::Vector2d& other_position,
                                   const Eigen::Vector2d& other_velocity,
                                   double other_radius) const {
  const Eigen::Vector2d diff = other_position - self.position;
  const double centre = diff.norm();
  if (centre > params_.interaction_range || centre < 1e-9) {
    return Eigen::Vector2d::Zero();
  }
  const Eigen::Vector2d e = diff / centre;
  // Overlap makes the push grow, but keep it bounded.
  const double d = std::max(
      -0.5, centre - (self.radius + other_radius) + 2.0 * params_.reference_radius);
  Eigen::Vector2d f =
      agents::MoussaidForce(params_.Moussaid(), e, d, self.velocity - other_velocity);
  if (!heading.isZero()) {
    const double cos_half_fov = std::cos(0.5 * params_.fov_deg * M_PI / 180.0);
    if (heading.dot(e) < cos_half_fov) f *= params_.behind_weight;
  }
  return f;
}

void Crowd::Step(double t, double dt, const RobotAgent* robot) {
  CHECK_GT(dt, 0.0);
  if (model_ == PeopleModel::kOrca) {
    StepOrca(t, dt, robot);
    return;
  }
  const int n = static_cast<int>(people_.size());
  const bool slow = params_.slow_for_bodies;
  for (int i = 0; i < n; ++i) {
    Person& p = people_[i];
    const PersonSpec& spec = specs_[i];
    forces_[i].setZero();
    if (!Moved(i)) continue;  // set from the recording after the step
    Eigen::Vector2d desired = Eigen::Vector2d::Zero();
    if (!p.arrived && t >= spec.start_time) {
      desired = DesiredDirection(i) * p.desired_speed;
    }
    // Slowing for bodies needs the interactions apart from the relaxation;
    // without it the sum keeps its old order, so old results reproduce.
    Eigen::Vector2d f = slow ? Eigen::Vector2d::Zero()
                             : Eigen::Vector2d((desired - p.velocity) / params_.tau);
    const double speed = p.velocity.norm();
    const Eigen::Vector2d heading =
        speed > 0.1 ? Eigen::Vector2d(p.velocity / speed)
                    : (desired.isZero() ? Eigen::Vector2d::Zero()
                                        : Eigen::Vector2d(desired.normalized()));
    for (int j = 0; j < n; ++j) {
      if (j == i || !people_[j].active) continue;
      f += Interaction(p, heading, people_[j].position, people_[j].velocity,
                       people_[j].radius);
    }
    if (robot != nullptr && p.react_to_robot) {
      f += params_.robot_factor * Interaction(p, heading, robot->position,
                                              robot->velocity, robot->radius);
    }
    if (params_.wall_nearest_only) {
      closest_.clear();
      double distance = 0.0;
      const int nearest = world_->NearestObstacle(p.position, &distance);
      if (nearest >= 0 && distance < params_.wall_cutoff) {
        closest_.push_back(world_->obstacles()[nearest].ClosestPoint(p.position));
      }
    } else {
      world_->ClosestPoints(p.position, params_.wall_cutoff, &closest_);
    }
    for (const Eigen::Vector2d& c : closest_) {
      const Eigen::Vector2d away = p.position - c;
      const double centre = away.norm();
      if (centre < 1e-9) continue;
      const double d = centre - p.radius + params_.reference_radius;
      f += params_.wall_strength / params_.wall_range *
           std::exp(-d / params_.wall_range) * (away / centre);
    }
    const std::vector<int>& members = navigation_[i].group_members;
    if (!members.empty() && params_.group_strength > 0.0) {
      Eigen::Vector2d centre = Eigen::Vector2d::Zero();
      for (int j : members) centre += people_[j].position;
      centre /= static_cast<double>(members.size());
      const Eigen::Vector2d to_centre = centre - p.position;
      const double threshold = 0.5 * static_cast<double>(members.size());
      if (to_centre.norm() > threshold) {
        f += params_.group_strength * to_centre.normalized();
      }
    }
    if (slow) {
      // The relaxation toward desired + tau * interactions is the same
      // force as above; the velocity it relaxes to is what gets slowed.
      const Eigen::Vector2d wanted = desired + params_.tau * f;
      f = (SlowForBodies(i, wanted, robot) - p.velocity) / params_.tau;
    }
    if (params_.noise_std > 0.0) {
      const double nx = unit_normal_(behaviour_rng_);
      const double ny = unit_normal_(behaviour_rng_);
      f += params_.noise_std * Eigen::Vector2d(nx, ny);
    }
    forces_[i] = f;
  }
  Integrate(dt, robot);
  MoveReplayed(t + dt);
}

void Crowd::StepOrca(double t, double dt, const RobotAgent* robot) {
  // CrowdNav gives ORCA each radius plus 0.01 m, so that rounding in dense
  // crowds does not let bodies overlap.
  constexpr double kRadiusMargin = 0.01;  // m
  const int n = static_cast<int>(people_.size());
  orca_agents_.resize(n);
  for (int i = 0; i < n; ++i) {
    orca_agents_[i].position = people_[i].position;
    orca_agents_[i].velocity = people_[i].velocity;
    orca_agents_[i].radius = people_[i].radius + kRadiusMargin;
    // Replayed people follow their recording: they do not avoid anyone.
    orca_agents_[i].reciprocal = Moved(i);
  }
  orca_velocities_.resize(n);
  for (int i = 0; i < n; ++i) {
    Person& p = people_[i];
    if (specs_[i].replay != nullptr) continue;  // set from the recording
    Eigen::Vector2d preferred = Eigen::Vector2d::Zero();
    if (!p.arrived && t >= specs_[i].start_time) {
      preferred = agents::KeepRight(DesiredDirection(i) * p.desired_speed);
    }
    orca_neighbours_.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i && people_[j].active) orca_neighbours_.push_back(orca_agents_[j]);
    }
    // The robot does not run ORCA, so people who see it take all of the
    // avoidance (CrowdNav's people assume it takes half).
    if (robot != nullptr && p.react_to_robot) {
      agents::OrcaAgent r;
      r.position = robot->position;
      r.velocity = robot->velocity;
      r.radius = robot->radius;
      r.reciprocal = false;
      orca_neighbours_.push_back(r);
    }
    orca_velocities_[i] = agents::OrcaVelocity(
        orca_agents_[i], preferred, p.desired_speed, orca_neighbours_,
        *orca_obstacles_, orca_.orca, dt, &orca_scratch_);
  }
  for (int i = 0; i < n; ++i) {
    if (!Moved(i)) continue;
    people_[i].velocity = orca_velocities_[i];
    people_[i].position += orca_velocities_[i] * dt;
  }
  MoveReplayed(t + dt);
}

void Crowd::MoveReplayed(double t) {
  for (size_t i = 0; i < people_.size(); ++i) {
    Person& p = people_[i];
    if (specs_[i].replay != nullptr) {
      specs_[i].replay->StateAt(t, &p.position, &p.velocity, &p.active);
    }
  }
}

Eigen::Vector2d Crowd::SlowForBodies(int i, const Eigen::Vector2d& wanted,
                                     const RobotAgent* robot) const {
  const Person& p = people_[i];
  const double range2 = params_.interaction_range * params_.interaction_range;
  // Their walker also turns to the nearest free direction; here the social
  // force has chosen the direction, and turning it as well holds walkers at
  // a door whose exit a robot partly blocks (sim/README.md).
  return agents::SlowForBodies(
      p.position, p.radius, wanted, params_.collision_time,
      [&](const auto& consider) {
        for (size_t j = 0; j < people_.size(); ++j) {
          if (static_cast<int>(j) == i) continue;
          const Person& q = people_[j];
          if (!q.active || (q.position - p.position).squaredNorm() > range2) {
            continue;
          }
          consider(q.position, q.velocity, q.radius);
        }
        if (robot != nullptr && p.react_to_robot) {
          consider(robot->position, robot->velocity, robot->radius);
        }
      });
}

void Crowd::Integrate(double dt, const RobotAgent* robot) {
  const int n = static_cast<int>(people_.size());
  contact_pairs_.clear();
  near_walls_.clear();
  near_robot_.clear();
  if (params_.bodies) {
    // Who can touch whom within the step: centres closer than the radii plus
    // what both can cover in dt (speed now plus what the force adds).
    auto reach = [&](int i) {
      return (people_[i].velocity.norm() + forces_[i].norm() * dt) * dt;
    };
    constexpr double kSlack = 0.01;  // m
    for (int i = 0; i < n; ++i) {
      const Person& p = people_[i];
      if (!Moved(i)) continue;
      const double ri = reach(i);
      for (int j = i + 1; j < n; ++j) {
        const Person& q = people_[j];
        if (!Moved(j)) continue;
        const double limit = p.radius + q.radius + ri + reach(j) + kSlack;
        if ((p.position - q.position).squaredNorm() < limit * limit) {
          contact_pairs_.emplace_back(i, j);
        }
      }
      if (world_->Distance(p.position) < p.radius + ri + kSlack) {
        near_walls_.push_back(i);
      }
      if (robot != nullptr) {
        const double limit =
            p.radius + robot->radius + ri + robot->velocity.norm() * dt + kSlack;
        if ((p.position - robot->position).squaredNorm() < limit * limit) {
          near_robot_.push_back(i);
        }
      }
    }
  }
  if (contact_pairs_.empty() && near_walls_.empty() && near_robot_.empty()) {
    for (int i = 0; i < n; ++i) {
      if (!Moved(i)) continue;
      Person& p = people_[i];
      p.velocity += forces_[i] * dt;
      const double cap = params_.max_speed_factor * p.desired_speed;
      const double speed = p.velocity.norm();
      if (speed > cap) p.velocity *= cap / speed;
      p.position += p.velocity * dt;
    }
    return;
  }
  // Bodies are stiff (k / m = 1500 s^-2, omega = 39 rad/s with the published
  // constants): sub-steps of at most 5 ms, and omega h <= 0.5 for stiffer
  // settings, keep the explicit integration of the contacts stable and their
  // overlap accurate.
  const double omega = std::sqrt(params_.body_stiffness / params_.mass);
  const double max_substep = std::min(0.005, 0.5 / std::max(omega, 1e-9));
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / max_substep)));
  const double h = dt / substeps;
  accelerations_.resize(n);
  for (int s = 0; s < substeps; ++s) {
    for (int i = 0; i < n; ++i) accelerations_[i] = forces_[i];
    AddBodyForces(robot, s * h, h);
    for (int i = 0; i < n; ++i) {
      if (!Moved(i)) continue;
      Person& p = people_[i];
      p.velocity += accelerations_[i] * h;
      const double cap = params_.max_speed_factor * p.desired_speed;
      const double speed = p.velocity.norm();
      if (speed > cap) p.velocity *= cap / speed;
      p.position += p.velocity * h;
    }
  }
}

void Crowd::AddBodyForces(const RobotAgent* robot, double robot_shift,
                          double substep) {
  const double k = params_.body_stiffness / params_.mass;
  const double kappa = params_.body_friction / params_.mass;
  // Friction drives the tangential velocities together; the coefficient
  // kappa g / m grows with the overlap, so it is capped at what equalises
  // them within one sub-step (half each for two people), which keeps it
  // stable at any overlap.
  auto contact = [&](const Eigen::Vector2d& normal, double overlap,
                     const Eigen::Vector2d& relative_velocity, double cap) {
    const Eigen::Vector2d tangent(-normal.y(), normal.x());
    const double friction = std::min(kappa * overlap, cap / substep);
    return Eigen::Vector2d(k * overlap * normal +
                           friction * relative_velocity.dot(tangent) * tangent);
  };
  for (const auto& [i, j] : contact_pairs_) {
    const Person& p = people_[i];
    const Person& q = people_[j];
    const Eigen::Vector2d diff = p.position - q.position;
    const double d = diff.norm();
    const double overlap = p.radius + q.radius - d;
    if (overlap <= 0.0 || d < 1e-9) continue;
    const Eigen::Vector2d a = contact(diff / d, overlap, q.velocity - p.velocity, 0.5);
    accelerations_[i] += a;
    accelerations_[j] -= a;
  }
  if (robot != nullptr) {
    const Eigen::Vector2d rp = robot->position + robot->velocity * robot_shift;
    for (int i : near_robot_) {
      const Person& p = people_[i];
      const Eigen::Vector2d diff = p.position - rp;
      const double d = diff.norm();
      const double overlap = p.radius + robot->radius - d;
      if (overlap <= 0.0 || d < 1e-9) continue;
      accelerations_[i] += contact(diff / d, overlap, robot->velocity - p.velocity, 1.0);
    }
  }
  for (int i : near_walls_) {
    const Person& p = people_[i];
    world_->ClosestPoints(p.position, p.radius, &closest_);
    for (const Eigen::Vector2d& c : closest_) {
      const Eigen::Vector2d diff = p.position - c;
      const double d = diff.norm();
      // A centre inside an obstacle has no direction out; the route and the
      // wall force keep people from getting there.
      if (d < 1e-9) continue;
      accelerations_[i] += contact(diff / d, p.radius - d, -p.velocity, 1.0);
    }
  }
}

}  // namespace sim
}  // namespace mpteb
