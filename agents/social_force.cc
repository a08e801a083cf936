#include "agents/social_force.h"

#include <cmath>

namespace mpteb {
namespace agents {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

Eigen::Vector2d MoussaidForce(const MoussaidParams& params,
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
      -params.strength * sign *
      std::exp(base - std::pow(params.n * b * theta, 2));
  return velocity_amount * t + angle_amount * left;
}

double DistanceToContact(const Eigen::Vector2d& position,
                         const Eigen::Vector2d& direction, double speed,
                         double radius, const Eigen::Vector2d& other_position,
                         const Eigen::Vector2d& other_velocity,
                         double other_radius, Eigen::Vector2d* normal) {
  // |q - c t| = R with q the other's offset and c the closing velocity:
  // |c|^2 t^2 - 2 (q . c) t + |q|^2 - R^2 = 0, the first root t >= 0.
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d q = other_position - position;
  const Eigen::Vector2d c = speed * direction - other_velocity;
  const double closing = q.dot(c);
  if (closing <= 0.0) return kNever;
  const double r = radius + other_radius;
  const double gap = q.squaredNorm() - r * r;
  double t = 0.0;
  if (gap > 0.0) {
    const double cc = c.squaredNorm();
    const double discriminant = closing * closing - cc * gap;
    if (discriminant < 0.0) return kNever;
    t = gap / (closing + std::sqrt(discriminant));
  }
  if (normal != nullptr) {
    const Eigen::Vector2d at_contact = q - c * t;
    const double n = at_contact.norm();
    *normal = n > 1e-12 ? Eigen::Vector2d(at_contact / n) : direction;
  }
  return speed * t;
}

}  // namespace agents
}  // namespace mpteb
