// Reference motions for the paper 2 examples:
//   QuinticProfile     s(t) from 0 to 1 on [t0, t0 + T] with zero end velocities and
//                      accelerations, s = 10 u^3 - 15 u^4 + 6 u^5, u = (t - t0)/T (Example 1:
//                      "zero initial and final velocities and accelerations")
//   JointQuintic       q_d(t) = q_start + (q_goal - q_start) s(t)
//   CirclePath         a planar end-effector circle (Example 2: centre (11.5, 6.5) m, R = 1.5 m),
//                      travelled at the angle phi(t) = phi0 + 2 pi revolutions s(t), so that the
//                      end effector starts and stops at rest
#pragma once

#include <Eigen/Core>

namespace recoverdyn::runtime {

struct QuinticProfile {
  double start_time = 0;
  double duration = 1;
  // s, ds/dt, d2s/dt2 at t (constant 0 before start_time, 1 after the end).
  void evaluate(double t, double& s, double& s_dot, double& s_ddot) const;
};

struct JointQuintic {
  Eigen::VectorXd start, goal;
  QuinticProfile profile;
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
};

struct CirclePath {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1;
  double start_angle = 0;   // phi0 (rad), measured from the +x axis about the centre
  double revolutions = 1;   // signed: negative runs clockwise
  QuinticProfile profile;
  void evaluate(double t, Eigen::Vector2d& x, Eigen::Vector2d& v, Eigen::Vector2d& a) const;
  Eigen::Vector2d point(double t) const;
};

}  // namespace recoverdyn::runtime
