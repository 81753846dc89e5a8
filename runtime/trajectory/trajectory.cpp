#include "runtime/trajectory/trajectory.hpp"

#include <cmath>
#include <stdexcept>

namespace recoverdyn::runtime {

void QuinticProfile::evaluate(double t, double& s, double& s_dot, double& s_ddot) const {
  if (!(duration > 0)) throw std::invalid_argument("quintic profile: duration must be positive");
  const double u = (t - start_time) / duration;
  if (u <= 0) {
    s = s_dot = s_ddot = 0;
    return;
  }
  if (u >= 1) {
    s = 1;
    s_dot = s_ddot = 0;
    return;
  }
  const double u2 = u * u, u3 = u2 * u;
  s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
  s_dot = 30.0 * u2 * (1.0 - u) * (1.0 - u) / duration;
  s_ddot = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (duration * duration);
}

void JointQuintic::evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const {
  double s, sd, sdd;
  profile.evaluate(t, s, sd, sdd);
  const Eigen::VectorXd delta = goal - start;
  q = start + s * delta;
  qd = sd * delta;
  qdd = sdd * delta;
}

void CirclePath::evaluate(double t, Eigen::Vector2d& x, Eigen::Vector2d& v, Eigen::Vector2d& a) const {
  double s, sd, sdd;
  profile.evaluate(t, s, sd, sdd);
  const double sweep = 2.0 * M_PI * revolutions;
  const double phi = start_angle + sweep * s, phi_dot = sweep * sd, phi_ddot = sweep * sdd;
  const Eigen::Vector2d radial(std::cos(phi), std::sin(phi)), tangent(-std::sin(phi), std::cos(phi));
  x = centre + radius * radial;
  v = radius * phi_dot * tangent;
  a = radius * (phi_ddot * tangent - phi_dot * phi_dot * radial);
}

Eigen::Vector2d CirclePath::point(double t) const {
  Eigen::Vector2d x, v, a;
  evaluate(t, x, v, a);
  return x;
}

}  // namespace recoverdyn::runtime
