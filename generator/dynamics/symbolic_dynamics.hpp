// The symbolic equations of motion of a described robot, H(q) qdd + C(q, qd) qd + g(q) = tau
// (paper 1 eq. 1), in the coordinates the base mode implies:
//   fixed          the joint coordinates
//   floating       base coordinates (planar x0, y0, theta0; spatial base twist in the base frame:
//                  vx0, vy0, vz0, wx0, wy0, wz0 as quasi-velocities) followed by the joints
//   free-floating  the joint coordinates; the base is eliminated by momentum conservation
//   attitude-controlled  base attitude (planar theta0; spatial wx0, wy0, wz0 quasi-velocities,
//                  rx0..rz0) then the joints; linear momentum eliminated (paper 2 eq. 27)
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/dynamics/christoffel.hpp"
#include "generator/dynamics/free_floating_reduction.hpp"
#include "generator/dynamics/mass_matrix.hpp"
#include "generator/model/kinematic_model.hpp"

#include <optional>

namespace recoverdyn {

struct SymbolicDynamics {
  const RobotDescription* robot = nullptr;
  KinematicModel kinematics;
  std::vector<Coordinate> coordinates;  // rows of H
  bool quasi_velocity_base = false;     // spatial floating: base rows use the body twist
  GiNaC::matrix inertia;                // H
  GiNaC::ex kinetic_energy;             // 1/2 qd^T H qd
  VelocityTerms velocity;               // Christoffel symbols, C, C qd (with the Euler-Poincare
                                        // terms of a quasi-velocity base folded into C)
  bool christoffel_terms = true;        // false: `velocity` holds the Euler-Poincare terms only
  GiNaC::matrix euler_poincare_bias;    // n x 1: the part of C qd that is not sum c_ijk qd_j qd_k
                                        // (quasi-velocity bases; zero otherwise)
  std::optional<GiNaC::matrix> gravity;      // g(q) = dV/dq for fixed bases in a gravity field
  GiNaC::ex potential_energy = 0;            // gravity + elastic
  // Flexible joints (paper 2): coordinates are [base..., q, theta_m]; the equations of motion are
  // H Theta_dd + C Theta_d + spring_force + damping_force = motor_input tau (eqs. 19b, 21b, 23).
  GiNaC::ex elastic_potential = 0;            // eq. (16a)
  GiNaC::ex dissipation = 0;                  // Rayleigh function, eq. (16b)
  std::optional<GiNaC::matrix> spring_force;  // dV_el/dTheta
  std::optional<GiNaC::matrix> damping_force; // dD/dTheta_dot
  std::optional<GiNaC::matrix> motor_input;   // generalized forces per motor torque: [0; n] (eq. 19c)
  std::optional<FreeFloatingReduction> free_floating;  // free-floating bases
  std::optional<LinearMomentumReduction> attitude_controlled;  // attitude-controlled bases
  MassMatrixBlocks full_blocks;                         // with base twist (moving bases)
  GiNaC::matrix end_effector;                           // position, base frame (fixed: world)

  std::vector<GiNaC::symbol> parameter_symbols() const;  // design symbols in declaration order
  std::size_t dof() const { return coordinates.size(); }
};

// christoffel = false skips the Christoffel symbols and C (n^3 symbolic derivatives of H, the
// dominant cost for long chains) for callers that differentiate H numerically
// (numeric_evaluation.hpp); everything else is derived as usual.
struct DerivationOptions {
  bool christoffel = true;
};

SymbolicDynamics derive_dynamics(const RobotDescription& robot, const DerivationOptions& options = {});

// The rows of H as a tree (Featherstone's lambda over the coordinates): row k's parent row, -1
// at a root; floating-base rows form a chain the branches hang from. H_ik is then an exact zero
// unless one of i, k is the other's ancestor. Empty when H has no such zeros: a serial chain, a
// base eliminated by momentum conservation (it couples every branch), flexible joints.
std::vector<int> inertia_tree(const SymbolicDynamics& d);

}  // namespace recoverdyn
