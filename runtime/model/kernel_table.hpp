// The runtime's view of one generated robot: plain function pointers to the emitted kernels
// (which themselves are free functions with no virtual calls and no heap). The kernel fields
// follow from runtime/model/kernel_catalogue.def, the one list the generator also emits the
// headers and the <robot>_kernel_table.cpp adapters from. A robot is a table the runtime is
// handed (runtime::KernelRegistry); the runtime never includes or links generated code.
// All matrices are row-major. Every kernel takes the design parameters last as `p`:
// parameter_count values in parameter_names order (nullptr: the description's defaults).
#pragma once

namespace recoverdyn::runtime {

enum class KernelStatus { ok = 0, singular = 1 };

// attitude_controlled (paper 2 eq. 27, free-flying with reaction wheels): the base attitude theta0 is
// the first coordinate, actuated by the wheel torque; linear momentum is eliminated (system CM
// fixed), so base_cm_from_system_cm places the base, and there is no base_velocity map.
enum class BaseKind { fixed, floating, free_floating, attitude_controlled };

// Argument and result spelling of the catalogue rows in the runtime.
#define KERNEL_IN(name, rows, cols, doc) const double* name
#define KERNEL_OUT(name, rows, cols, doc) double* name
#define KERNEL_SCALAR(name, doc) double name
#define KERNEL_PARAMETERS const double* p
#define KERNEL_THRESHOLD double singular_threshold
#define RECOVERDYN_RESULT_void void
#define RECOVERDYN_RESULT_double double
#define RECOVERDYN_RESULT_status KernelStatus
#define RECOVERDYN_FIELD_table(name, result, arguments) RECOVERDYN_RESULT_##result(*name) arguments = nullptr;
#define RECOVERDYN_FIELD_header(name, result, arguments)

// Paper 1 failure recovery for one coupled pair: joint `failed` has lost its torque, joint
// `sacrificed` drives it through the inertia coupling h_ij (eqs. 9-12). The recovery law's
// singular test is relative, |h_ij| < singular_threshold sqrt(|h_ii h_jj|) (eq. 9 divides by
// h_ij), the same test RecoveryController applies; Status::singular writes zeros.
struct RecoveryKernels {
  int failed = -1, sacrificed = -1;  // coordinate indices
#define RECOVERDYN_KERNEL(scope, name, result, arguments, doc)
#define RECOVERDYN_PAIR_KERNEL(scope, name, joint_word, result, arguments, doc) \
  RECOVERDYN_FIELD_##scope(name, result, arguments)
#include "runtime/model/kernel_catalogue.def"
#undef RECOVERDYN_KERNEL
#undef RECOVERDYN_PAIR_KERNEL
};

struct KernelTable {
  const char* name = nullptr;               // robot name (description's `robot`)
  int dof = 0;                              // rows of H
  const char* const* coordinate_names = nullptr;  // dof names (q1, q2, ... / x0, y0, theta0, ...)
  bool planar = false;
  BaseKind base = BaseKind::fixed;
  int link_count = 0;                       // bodies after the base
  // Kinematic tree (Featherstone's parent array lambda): link_parents[k] is the link joint k is
  // mounted on, -1 for the base; link_count entries, parents first. nullptr: a serial chain
  // (lambda(k) = k - 1).
  const int* link_parents = nullptr;
  // The description's named end effectors (end_effectors: {name: {link, xyz}}) in file order: the
  // rows of end_effectors and the row blocks of the stacked Jacobians. The first is also the
  // single end_effector. 0 / nullptr for a description without them.
  int end_effector_count = 0;
  const char* const* end_effector_names = nullptr;
  const int* end_effector_links = nullptr;  // the link each is on (index as in link_parents)
  // Free-floating: base twist components of full_mass_matrix (planar 3, spatial 6).
  int base_twist_dim = 0;
  // Flexible joints (paper 2): coordinates [base..., q, theta_m], equations of motion
  // H Theta_dd + C Theta_d + spring_force + damping_force = N tau_motor (eqs. 19b, 21b, 23, 27);
  // forward/inverse dynamics then include the spring and damper forces and `tau` is N tau_motor
  // (+ the wheel torque on theta0 for attitude-controlled bases). Columns of N.
  int motor_count = 0;

  // Design parameters (the description's symbols): names and default values; kernels take
  // parameter_count values in this order.
  int parameter_count = 0;
  const char* const* parameter_names = nullptr;
  const double* parameter_defaults = nullptr;

  // The kernels of the catalogue (nullptr where the robot has none; see kernel_catalogue.def
  // for each one's meaning). Optional ones the runtime fills in: dynamics, nonlinear_effects,
  // forward_dynamics and kinetic_energy from H, b and the force kernels; generalized_jacobian and
  // inverse/forward_dynamics_derivatives by finite differences of the value kernels.
#define RECOVERDYN_KERNEL(scope, name, result, arguments, doc) RECOVERDYN_FIELD_##scope(name, result, arguments)
#define RECOVERDYN_PAIR_KERNEL(scope, name, joint_word, result, arguments, doc)
#include "runtime/model/kernel_catalogue.def"
#undef RECOVERDYN_KERNEL
#undef RECOVERDYN_PAIR_KERNEL

  // Failure-recovery kernels, one entry per coupled (failed, sacrificed) pair.
  int recovery_count = 0;
  const RecoveryKernels* recovery = nullptr;
};

#undef KERNEL_IN
#undef KERNEL_OUT
#undef KERNEL_SCALAR
#undef KERNEL_PARAMETERS
#undef KERNEL_THRESHOLD
#undef RECOVERDYN_RESULT_void
#undef RECOVERDYN_RESULT_double
#undef RECOVERDYN_RESULT_status
#undef RECOVERDYN_FIELD_table
#undef RECOVERDYN_FIELD_header

}  // namespace recoverdyn::runtime
