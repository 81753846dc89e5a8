// Elimination of an unactuated base by conservation of linear and angular momentum with zero
// initial momentum (paper 1 eqs. A2-A4 with [6]; paper 2 eqs. 10, 23-24, 48): the base twist
// is a linear function of the joint rates and the joint-space inertia matrix becomes the Schur
// complement H* = H_qq - H_bq^T H_bb^-1 H_bq. The system CM stays fixed at the origin.
#pragma once

#include "generator/dynamics/mass_matrix.hpp"

namespace recoverdyn {

struct FreeFloatingReduction {
  GiNaC::matrix reduced_inertia;       // H*(q), N x N
  GiNaC::matrix base_angular_map;      // w0 = base_angular_map * qdot (base frame; planar 1 x N)
  GiNaC::matrix base_linear_map;       // v0 (base CM velocity, base frame) = base_linear_map * qdot
  GiNaC::matrix locked_inertia;        // system inertia about the system CM, base axes (planar 1x1)
  // Angular momentum about the system CM = locked_inertia w0 + angular_momentum_map qdot; planar:
  // paper 1's D and (D1 + D2, D2) of eq. A2. H* = joint_inertia_cm - W^T locked^-1 W.
  GiNaC::matrix angular_momentum_map;  // W (angular dim x N)
  GiNaC::matrix joint_inertia_cm;      // H_qq - Hv^T Hv / M: joint block after the linear momentum
  GiNaC::ex locked_inertia_determinant;
};

FreeFloatingReduction reduce_free_floating(const MassMatrixBlocks& blocks, const GiNaC::ex& total_mass);

// Linear momentum only (CM fixed, base attitude kept: paper 2 eq. 27): the inertia matrix over
// (base angular velocity, joint rates) and the map (w0, qdot) -> base-CM velocity (base frame).
struct LinearMomentumReduction {
  GiNaC::matrix inertia;             // (angular + N) square
  GiNaC::matrix base_linear_map;     // linear_dim x (angular + N)
};
LinearMomentumReduction eliminate_linear_momentum(const MassMatrixBlocks& blocks, const GiNaC::ex& total_mass);

}  // namespace recoverdyn
