#include "sim/people.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "glog/logging.h"

namespace mpteb {
namespace sim {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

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

Eigen::Vector2d MoussaidForce(const SocialForceParams& params,
                              const Eigen::Vector2d& e, double distance,
                              const Eigen::Vector2d& relative) {
  // D = lambda (v_i - v_j) + e_ij, t = D / |D|, B = gamma |D|, theta the
  // signed angle from t to e_ij.
  const Eigen::Vector2d interaction = params.lambda * relative + e;
  const double length = interaction.norm();
  if (length < 1e-12) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d t = interaction / length;
  const Eigen::Vector2d left(-t.y(), t.x());
  const double b = params.gamma * length;
  const double theta = std::atan2(Cross(t, e), t.dot(e));
  // Exactly head-on (theta = 0) both would brake without turning; breaking
  // the tie toward the right makes both keep right, as people tend to.
  const double sign = theta < -1e-9 ? -1.0 : 1.0;
  const double base = -distance / b;
  const double velocity_amount =
      -params.strength *
      std::exp(base - std::pow(params.n_prime * b * theta, 2));
  const double angle_amount =
      -params.strength * sign * std::exp(base - std::pow(params.n * b * theta, 2));
  return velocity_amount * t + angle_amount * left;
}

Crowd::Crowd(const World* world, std::vector<PersonSpec> specs,
             const SocialForceParams& params, uint64_t population_seed,
             uint64_t behaviour_seed)
    : world_(world), specs_(std::move(specs)), params_(params),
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
    p.desired_speed = s.desired_speed >= 0.0 ? s.desired_speed : sampled;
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
      MoussaidForce(params_, e, d, self.velocity - other_velocity);
  if (!heading.isZero()) {
    const double cos_half_fov = std::cos(0.5 * params_.fov_deg * M_PI / 180.0);
    if (heading.dot(e) < cos_half_fov) f *= params_.behind_weight;
  }
  return f;
}

void Crowd::Step(double t, double dt, const RobotAgent* robot) {
  CHECK_GT(dt, 0.0);
  const int n = static_cast<int>(people_.size());
  for (int i = 0; i < n; ++i) {
    Person& p = people_[i];
    const PersonSpec& spec = specs_[i];
    if (spec.replay != nullptr) continue;  // moved by the recording below
    Eigen::Vector2d desired = Eigen::Vector2d::Zero();
    if (!p.arrived && t >= spec.start_time) {
      desired = DesiredDirection(i) * p.desired_speed;
    }
    Eigen::Vector2d f = (desired - p.velocity) / params_.tau;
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
    if (params_.noise_std > 0.0) {
      const double nx = unit_normal_(behaviour_rng_);
      const double ny = unit_normal_(behaviour_rng_);
      f += params_.noise_std * Eigen::Vector2d(nx, ny);
    }
    forces_[i] = f;
  }
  for (int i = 0; i < n; ++i) {
    Person& p = people_[i];
    if (specs_[i].replay != nullptr) {
      specs_[i].replay->StateAt(t + dt, &p.position, &p.velocity, &p.active);
      continue;
    }
    p.velocity += forces_[i] * dt;
    const double cap = params_.max_speed_factor * p.desired_speed;
    const double speed = p.velocity.norm();
    if (speed > cap) p.velocity *= cap / speed;
    p.position += p.velocity * dt;
  }
}

}  // namespace sim
}  // namespace mpteb
