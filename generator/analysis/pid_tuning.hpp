// Model-based gains of the motor-side PID (paper 2 eq. 34) by pole placement, eqs. (35)-(39):
// with the joint deflection neglected (theta_m = q) each joint is I_e theta_m_dd + b_e theta_m_d =
// n tau_m, I_e = n^2 I_m + I_L (36b), b_e = n^2 b_m + b_L (36c); the closed loop
// s^3 + (n k_d + b_e)/I_e s^2 + n k_p/I_e s + n k_i/I_e is matched to (s + a)(s + w)^2 (37),
// giving (38a)-(38c); w must satisfy 6/t_s < w < omega_res/5 with omega_res = sqrt(k/I_bar) and
// I_bar = n^2 I_m I_L/(n^2 I_m + I_L) (39a-39c).
#pragma once

#include "generator/dynamics/symbolic_dynamics.hpp"

#include <string>
#include <vector>

namespace recoverdyn {

struct PidTuningOptions {
  double w = 0.1;            // desired double pole (rad/s)
  double a_over_w = 5;       // a = (a_over_w) w, a >= 5 w (eq. 37)
  std::vector<double> q;     // configuration at which the link-side inertias are taken
  double motor_viscous = 0;  // b_m (Nms/rad), motor side
  double link_viscous = 0;   // b_L (Nms/rad), link side
  double settling_time = 0;  // t_s (s); 0: not checked
  // Link-side inertia I_L of joint i: "chain" = diagonal entry of the (momentum-reduced) link
  // inertia at q, i.e. everything the joint moves; "link" = link i alone about joint i.
  std::string inertia = "chain";
};

struct JointGains {
  std::string joint;
  double gear_ratio, stiffness, rotor_inertia;
  double link_inertia, effective_inertia, effective_damping;  // I_L, I_e, b_e
  double kp, kd, ki;
  double resonance;   // omega_res (rad/s)
  bool resonance_ok;  // w < omega_res / 5
  bool settling_ok;   // 6/t_s < w (true when t_s not given)
};

std::vector<JointGains> tune_motor_pid(const SymbolicDynamics& dynamics, const PidTuningOptions& options);

}  // namespace recoverdyn
