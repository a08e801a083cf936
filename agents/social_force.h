#ifndef MPTEB_AGENTS_SOCIAL_FORCE_H_
#define MPTEB_AGENTS_SOCIAL_FORCE_H_

// The pieces of the social force model that the simulator's people and the
// `sf` planner (the robot as a social-force agent) share.
//
// Interaction (Moussaid, Helbing, Garnier, Johansson, Combe & Theraulaz
// 2009, "Experimental study of the behavioural mechanisms underlying
// self-organization in human crowds", Proc. R. Soc. B 276:2755), the force
// on an agent from another at distance d along the unit e (from the agent
// to the other), relative velocity v_rel = v_self - v_other:
//   D = lambda v_rel + e,  t = D / |D|,  B = gamma |D|,
//   theta = the signed angle from t to e,  n_left = t turned left,
//   f = -A exp(-d / B) [exp(-(n' B theta)^2) t
//                       + sign(theta) exp(-(n B theta)^2) n_left],
// exactly head-on (theta = 0) broken toward the right.
//
// Slowing for bodies ahead (Moussaid, Helbing & Theraulaz 2011, "How simple
// rules determine pedestrian behavior and crowd disasters", PNAS 108:6884):
// the speed toward a body is at most d_h / tau, d_h the distance walked
// before touching it (it keeping its velocity), tau = 0.5 s.

#include <limits>

#include "Eigen/Core"

namespace mpteb {
namespace agents {

struct MoussaidParams {
  double strength = 4.5;  // A, m/s^2 (their fit)
  double lambda = 2.0;
  double gamma = 0.35;
  double n = 2.0;
  double n_prime = 3.0;
};

Eigen::Vector2d MoussaidForce(const MoussaidParams& params,
                              const Eigen::Vector2d& e, double distance,
                              const Eigen::Vector2d& relative);

// Distance a body of radius `radius` at `position` walks along the unit
// `direction` at `speed` before it touches a body of `other_radius` at
// `other_position` that keeps `other_velocity`: the free distance of
// Moussaid et al. 2011.  +infinity when they never touch; 0 when they
// overlap already and are closing.  `normal` (optional) receives the unit
// vector from the one to the other at the contact.
double DistanceToContact(const Eigen::Vector2d& position,
                         const Eigen::Vector2d& direction, double speed,
                         double radius, const Eigen::Vector2d& other_position,
                         const Eigen::Vector2d& other_velocity,
                         double other_radius,
                         Eigen::Vector2d* normal = nullptr);

// The velocity `wanted` of a body at `position` with its approach to the
// bodies ahead slowed so that it keeps collision_time before touching any:
// for the body touched first, the component of the velocity along the line
// of contact is scaled by d_h / (collision_time |wanted|) and the part along
// the body's side is kept (head-on this is the 2011 rule exactly; a walker
// that would graze a body slides past it instead of stopping); then the next
// body the new velocity would touch, three times.  for_each_body(consider)
// calls consider(position, velocity, radius) for every body to look at.
template <typename ForEachBody>
Eigen::Vector2d SlowForBodies(const Eigen::Vector2d& position, double radius,
                              const Eigen::Vector2d& wanted,
                              double collision_time,
                              ForEachBody&& for_each_body) {
  Eigen::Vector2d w = wanted;
  constexpr int kPasses = 3;
  for (int pass = 0; pass < kPasses; ++pass) {
    const double speed = w.norm();
    if (speed < 1e-9) break;
    const Eigen::Vector2d u = w / speed;
    double free = std::numeric_limits<double>::infinity();
    Eigen::Vector2d normal = Eigen::Vector2d::Zero();
    for_each_body([&](const Eigen::Vector2d& other_position,
                      const Eigen::Vector2d& other_velocity,
                      double other_radius) {
      Eigen::Vector2d n;
      const double d =
          DistanceToContact(position, u, speed, radius, other_position,
                            other_velocity, other_radius, &n);
      if (d < free) {
        free = d;
        normal = n;
      }
    });
    const double factor = free / (collision_time * speed);
    if (factor >= 1.0) break;
    const double approach = w.dot(normal);
    if (approach <= 0.0) break;
    w -= (1.0 - factor) * approach * normal;
  }
  return w;
}

}  // namespace agents
}  // namespace mpteb

#endif  // MPTEB_AGENTS_SOCIAL_FORCE_H_
