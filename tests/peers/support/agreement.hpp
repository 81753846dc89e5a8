// Cross-validation of recoverdyn's dynamics against an independent engine at random states.
// Everything is compared in quantities that do not depend on how either side parametrizes the
// base motion:
//   fixed base      H(q) and C(q, qd) qd + g(q), joint space (paper 1 eq. 1)
//   free-floating   the momentum-reduced H* = H_qq - H_bq^T H_bb^-1 H_bq and
//                   c* = c_q - H_bq^T H_bb^-1 c_b of the peer's full free-joint model, at the
//                   base twist recoverdyn's momentum maps give (paper 1 eqs. A2-A4, paper 2
//                   eqs. 23-24): H* qdd + c* = tau is what the joints feel with the base force
//                   free, whatever coordinates describe the base
//   floating        the full (6 + N) H and bias in recoverdyn's quasi-velocities (base-frame
//                   twist of the base CM: v then w), obtained from the peer's by the exact
//                   velocity transformation nu_peer = T nu: H = T^T M T, c = T^T (c_peer + M Tdot nu)
#pragma once

#include "tests/peers/support/peer_engine.hpp"
#include "tests/peers/support/reference_robot.hpp"

#include <string>

namespace recoverdyn::peers {

struct AgreementReport {
  std::string robot, peer;
  int states = 0;
  double mass_matrix_error = 0;  // max over states of max|dH| / max|H_peer|
  double bias_error = 0;         // same for the bias (+ gravity)
  // free-floating: the peer's base momentum at recoverdyn's base twist, relative to the momentum
  // the joints alone would carry (0 when recoverdyn's momentum maps are right)
  double momentum_residual = -1;
  // Generated kernels (when generated/ holds this robot) against the peer; -1 if not compared.
  double kernel_mass_matrix_error = -1;
  double kernel_bias_error = -1;
  std::string summary() const;
};

// Relative disagreement max|a - b| / max|b| (b: the peer's value).
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

AgreementReport compare_with_peer(const ReferenceRobot& robot, PeerEngine& peer, int states, unsigned seed);

// Agreement the suite demands: double-precision evaluation of identical physics through
// different algorithms (recursive Newton-Euler / CRBA vs. closed-form expressions).
constexpr double agreement_tolerance = 1e-9;

}  // namespace recoverdyn::peers
