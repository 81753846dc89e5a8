// The runtime's view of one generated robot: plain function pointers to the emitted kernels
// (which themselves are free functions with no virtual calls and no heap). generated/registry.cpp
// (emitted by `recoverdyn generate --registry`) lists every robot committed in generated/.
// All matrices are row-major; kernels use the description's default parameters.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace recoverdyn::runtime {

enum class KernelStatus { ok = 0, singular = 1 };

// attitude_controlled (paper 2 eq. 27, free-flying with reaction wheels): the base attitude theta0 is
// the first coordinate, actuated by the wheel torque; linear momentum is eliminated (system CM
// fixed), so base_cm_from_system_cm places the base, and there is no base_velocity map.
enum class BaseKind { fixed, floating, free_floating, attitude_controlled };

struct KernelTable {
  const char* name = nullptr;               // robot name (description's `robot`)
  int dof = 0;                              // rows of H
  const char* const* coordinate_names = nullptr;  // dof names (q1, q2, ... / x0, y0, theta0, ...)
  bool planar = false;
  BaseKind base = BaseKind::fixed;
  int link_count = 0;                       // bodies after the base

  // H(q) (dof x dof), bias b = C(q,qd) qd, gravity g(q) (nullptr when the robot has none).
  void (*mass_matrix)(const double* q, double* H) = nullptr;
  void (*bias)(const double* q, const double* qd, double* b) = nullptr;
  void (*coriolis_matrix)(const double* q, const double* qd, double* C) = nullptr;
  void (*gravity)(const double* q, double* g) = nullptr;
  // tau = H qdd + b (+ g)
  void (*inverse_dynamics)(const double* q, const double* qd, const double* qdd, double* tau) = nullptr;
  // qdd = H^-1 (tau - b - g); singular when H is not positive definite numerically.
  KernelStatus (*forward_dynamics)(const double* q, const double* qd, const double* tau, double* qdd) = nullptr;
  double (*kinetic_energy)(const double* q, const double* qd) = nullptr;
  double (*potential_energy)(const double* q) = nullptr;  // nullptr without gravity

  // Free-floating only: base angular velocity (planar 1, spatial 3) and base-CM linear velocity
  // (planar 2, spatial 3), both in the base frame, from momentum conservation.
  void (*base_velocity)(const double* q, const double* qd, double* omega0, double* v0) = nullptr;
  // Positions in the base frame (fixed base: the world frame) of every link-frame origin
  // (link_count x 3, row-major) and of the end effector (3).
  void (*link_origins)(const double* q, double* origins) = nullptr;
  void (*end_effector)(const double* q, double* x) = nullptr;
  void (*end_effector_jacobian)(const double* q, double* J) = nullptr;  // 3 x dof (base at rest)
  // Free-floating only: CM of the base body relative to the system CM, base frame (3), so that
  // inertial positions are r = R0 (p_base_frame + base_cm_offset).
  void (*base_cm_from_system_cm)(const double* q, double* r) = nullptr;

  // Added by the runtime (issue 5). Free-floating only: the full floating-base mass matrix before
  // the base is eliminated, base twist first (planar vx, vy, w; spatial v(3), w(3); base-CM
  // velocity and base angular velocity in the base frame), then the joints; size
  // (base_twist_dim + dof)^2, row-major. Its base rows times (v0, w0, qd) are the system's linear
  // and angular momentum (about the base CM, base axes): the simulator's momentum monitor uses it
  // as a check that is independent of base_velocity. nullptr: that monitor is not reported.
  int base_twist_dim = 0;
  void (*full_mass_matrix)(const double* q, double* H) = nullptr;

  // Added for flexible joints (paper 2, issue 6). Coordinates are [base..., q, theta_m] and the
  // equations of motion H Theta_dd + C Theta_d + spring_force + damping_force = N tau_motor
  // (eqs. 19b, 21b, 23, 27). With these kernels present, forward_dynamics / inverse_dynamics
  // include the spring and damper forces (the generated ones do), and `tau` there is the
  // generalized force N tau_motor (+ the wheel torque on theta0 for attitude-controlled bases).
  int motor_count = 0;                                             // columns of N
  void (*spring_force)(const double* q, double* f) = nullptr;      // dV_el/dTheta (eq. 16a), dof
  void (*damping_force)(const double* qd, double* f) = nullptr;    // dD/dTheta_dot (eq. 16b), dof
  void (*motor_input)(double* N) = nullptr;                        // dof x motor_count (eq. 19c)
  // Free-floating: the generalized Jacobian J* (3 x dof, base-frame components of the inertial
  // end-effector velocity relative to the system CM, zero momentum). nullptr: the runtime takes
  // finite differences of the inertial end-effector position.
  void (*generalized_jacobian)(const double* q, double* J) = nullptr;
};

// Every generated robot linked into this binary.
const std::vector<const KernelTable*>& kernel_registry();
// nullptr when no robot of that name is linked.
const KernelTable* find_kernels(const std::string& name);

}  // namespace recoverdyn::runtime
