// First derivatives of a control law, for the exact Jacobian of the closed loop that the stiff
// integrators use (runtime/simulation/closed_loop_jacobian.cpp) and for the closed-loop
// linearization of `recoverdyn linearize SCENARIO`. A law with states z of its own
// (stateful_controller.hpp) is
//     tau = T(t, q, qd, z),   zdot = Z(t, q, qd, z);
// its Jacobian holds dT/dq, dT/dqd, dT/dz, dT/dt (dof rows) and the same partials of Z
// (state_size rows; none for a law without states). A law gives them exactly where it is
// simple (PD eq. 23, motor PID eq. 34 and the attitude PID eq. 41b: linear in the state with
// reference terms in t) and by central differences of the law alone otherwise (the recovery law
// eq. 12 and the feedback linearization eq. 45 contain H, C and their inverses; the robot's
// own partials stay exact, only the law is differenced).
#pragma once

#include "runtime/model/robot_model.hpp"

namespace recoverdyn::runtime {

class Controller;
struct ControlResult;

struct ControlJacobian {
  Matrix dtau_dq, dtau_dqd, dtau_dz;
  Vector dtau_dt;
  Matrix dzdot_dq, dzdot_dqd, dzdot_dz;
  Vector dzdot_dt;
  // All blocks zero, sized for dof coordinates and `states` controller states.
  void reset(int dof, int states);
};

// Central differences of the law's torque (and state derivative) in every coordinate, rate,
// state and in t: step 6e-6 max(|x_k|, 1) (t: 6e-6 max(|t|, 1); a smaller floor lets round-off
// of the stiff laws' large torques dominate). Fails where the law fails at a probe.
ControlResult differenced_control_jacobian(const Controller& controller, int dof, double t, const Vector& q,
                                           const Vector& qd, const Vector& z, ControlJacobian& J);

}  // namespace recoverdyn::runtime
