// Paper 1 Fig. 2: the first joint of a two-link arm on an inertially fixed spacecraft fails
// (tau_1 = 0). The failure-recovery controller of eq. (12), emitted by `recoverdyn generate`,
// drives q1 to a set point with the second joint (sacrificed, q2 drifts). Because H does not
// depend on q1 (q1 is ignorable, eq. 16), q2dot also returns to zero. Integrated with RK4 on
// the generated forward dynamics. Exit status 0 when q1 has converged and the arm is at rest.
#include "pd1991_fixed_2link/pd1991_fixed_2link.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace arm = recoverdyn::generated::pd1991_fixed_2link;
using State = std::array<double, 4>;  // q1, q2, q1dot, q2dot

namespace {

const double q1_des = 0.6, kp = 4.0, kd = 4.0;

bool derivative(const State& x, State& dx) {
  const double q[2] = {x[0], x[1]}, qd[2] = {x[2], x[3]};
  const double z_des[1] = {q1_des}, gains_p[1] = {kp}, gains_d[1] = {kd};
  double tau[2], qdd[2];
  if (arm::failure_recovery_torque_failed_q1_sacrificed_q2(q, qd, z_des, gains_p, gains_d, tau) != arm::Status::ok)
    return false;  // h12 ~ 0: the failed joint cannot be driven from here
  if (arm::forward_dynamics(q, qd, tau, qdd) != arm::Status::ok) return false;
  dx = {x[2], x[3], qdd[0], qdd[1]};
  return true;
}

}  // namespace

int main() {
  State x = {0.0, 0.8, 0.0, 0.0};
  const double dt = 1e-3;
  for (int step = 0; step <= 15000; ++step) {
    if (step % 2500 == 0)
      std::printf("t = %5.2f s  q1 = %+.6f  q2 = %+.6f  q1dot = %+.2e  q2dot = %+.2e\n", step * dt, x[0], x[1], x[2],
                  x[3]);
    State k1, k2, k3, k4, y;
    bool ok = derivative(x, k1);
    for (int i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    ok = ok && derivative(y, k2);
    for (int i = 0; i < 4; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    ok = ok && derivative(y, k3);
    for (int i = 0; i < 4; ++i) y[i] = x[i] + dt * k3[i];
    ok = ok && derivative(y, k4);
    if (!ok) {
      std::printf("singular configuration (h12 = 0) at t = %.3f s\n", step * dt);
      return 1;
    }
    for (int i = 0; i < 4; ++i) x[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const bool converged = std::fabs(x[0] - q1_des) < 1e-4 && std::fabs(x[2]) < 1e-4 && std::fabs(x[3]) < 1e-4;
  std::printf("%s: q1 = %.6f (set point %.3f)\n", converged ? "recovered" : "NOT converged", x[0], q1_des);
  return converged ? 0 : 1;
}
