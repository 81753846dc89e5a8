// The inertia matrix from the kinetic energy T = 1/2 sum_k (m_k v_k.v_k + w_k.I_k w_k)
// (paper 1 eq. 1): H = sum_k m_k Jv_k^T Jv_k + Jw_k^T I_k Jw_k, which is exactly
// d^2 T / dqdot dqdot^T. For a moving base the base twist (in the base frame: linear
// velocity of the base CM, then angular velocity) comes first in the velocity vector.
#pragma once

#include "generator/model/kinematic_model.hpp"

namespace recoverdyn {

struct MassMatrixBlocks {
  int linear_dim = 0;    // base linear velocity components (planar 2, spatial 3; fixed 0)
  int angular_dim = 0;   // base angular velocity components (planar 1, spatial 3; fixed 0)
  GiNaC::matrix full;    // (linear + angular + N) square, base twist first
};

// include_base: add the base twist columns (floating and free-floating bases).
MassMatrixBlocks mass_matrix_blocks(const KinematicModel& model, bool include_base);

// Sub-block [r0, r0+rows) x [c0, c0+cols).
GiNaC::matrix block(const GiNaC::matrix& m, unsigned r0, unsigned c0, unsigned rows, unsigned cols);

}  // namespace recoverdyn
