// The kernels of one robot, built from its symbolic dynamics by family (kernels/*.cpp), through
// one formulation chosen per robot (kernels/formulation.hpp: Lagrangian or spatial recursions);
// every public kernel's signature comes from the catalogue (runtime/model/kernel_catalogue.def):
//   every robot    mass_matrix, bias (= C qd), coriolis_matrix, inverse_dynamics,
//                  forward_dynamics (emitted L D L^T), kinetic_energy, momentum (= H qd),
//                  end_effector, end_effector_jacobian, link_origins; gravity and
//                  potential_energy in a gravity field; christoffel where asked;
//                  spring_force, damping_force for flexible joints (paper 2 eqs. 16a, 16b)
//   free-floating  full_mass_matrix (base twist first), base_velocity, generalized_jacobian,
//                  base_cm_from_system_cm. mass_matrix (H*), bias (C* qd) and inverse_dynamics
//                  eliminate the base symbolically, in closed form through the system CM, in one
//                  straight-line program each (SpatialRecursions::reduced_dynamics, paper 1 eqs.
//                  A2-A4); the other kernels (and the Lagrangian path) numerically, by the Schur
//                  complement of the emitted full inertia with c* = c_q - X^T c_b, X = H_bb^-1 H_bq.
//   paper 1        for every (failed i, sacrificed j) with h_ij not identically zero: the
//                  reduced dynamics H~, C~ of eqs. (9)-(11), the failure-recovery computed
//                  torque of eq. (12), and the PD law of eq. (23).
#pragma once

#include "generator/codegen/kernel_spec.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <string>
#include <vector>

namespace recoverdyn::codegen {

struct GenerateOptions {
  enum class Christoffel { automatic, always, never };
  Christoffel christoffel = Christoffel::automatic;  // automatic: dof <= 4
  // all: every kernel below. dynamics: mass_matrix and bias only (H and C qd, the quantities a
  // symbolic derivation such as SymPy's is compared on), derived by the recursions from the
  // kinematic model alone (no Lagrangian model, no exact analysis); rigid fixed or free-floating
  // chains only (dynamics_only_applies).
  enum class Kernels { all, dynamics };
  Kernels kernels = Kernels::all;
  // inverse/forward_dynamics_derivatives: forward differentiation unrolls 2 dof directions, so
  // the program grows like dof x the inverse dynamics; automatic: dof <= 8 (above, the runtime
  // differences the value kernels and `evaluate --derivatives` stays exact).
  enum class Derivatives { automatic, always, never };
  Derivatives derivatives = Derivatives::automatic;
  // The recovery law's singular test, relative: |h_ij| < threshold sqrt(|h_ii h_jj|) gives
  // Status::singular. The default is RecoveryController's (runtime/control/recovery_controller.hpp).
  double default_singular_threshold = 1e-3;
};

struct FailurePair {
  int failed = 0, sacrificed = 0;
  std::string failed_name, sacrificed_name;
};

struct RobotKernels {
  std::vector<KernelSpec> helpers;  // the generated source's anonymous namespace
  std::vector<KernelSpec> kernels;  // the public API, in header order
  std::vector<FailurePair> failure_pairs;
  std::vector<std::string> support_sources;  // numeric blocks the kernels use
  bool free_floating = false;
  bool has_gravity = false;
  bool flexible = false;
  bool christoffel = false;
  int base_dim = 0;  // free-floating: base twist components (planar 3, spatial 6)
  std::vector<std::string> notes;  // for the header comment
};

RobotKernels build_kernels(const SymbolicDynamics& dynamics, const GenerateOptions& options);

// Can Kernels::dynamics describe this robot? (Rigid serial chain, fixed or free-floating base.)
bool dynamics_only_applies(const RobotDescription& robot);
// The part of SymbolicDynamics that Kernels::dynamics reads: the robot, its kinematic model and
// coordinates (no Lagrangian inertia, bias or reductions).
SymbolicDynamics kinematic_dynamics(const RobotDescription& robot);

// Pairs (i, j), i != j, whose inertia coupling h_ij (paper 1: the failed joint i can be driven
// through joint j only if h_ij != 0) is not identically zero, decided exactly: h_ij evaluated
// in exact rationals at random rational torus points with random positive design parameters
// (a nonzero value certifies it; zero at every point means identically zero with error
// probability below (D/2^31)^points, Schwartz-Zippel). Free-floating robots: H* computed exactly
// from the full inertia by the Schur complement at each point.
std::vector<FailurePair> coupled_pairs(const SymbolicDynamics& dynamics, int points = 6);

}  // namespace recoverdyn::codegen
