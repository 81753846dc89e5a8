// The failure-recovery computed-torque law of paper 1, eqs. (8)-(12) (eq. 20 for the 2-link
// example). Joint i has failed (tau_i = 0) and joint j, dynamically coupled to it (h_ij != 0),
// is sacrificed. Row i of H qdd + b + g = tau with tau_i = 0 (eq. 8) gives (eq. 9)
//     qdd_j = -(sum_{m != j} h_im qdd_m + b_i + g_i) / h_ij;
// substituting it into the other rows r != i gives the reduced system (eq. 10)
//     H~ zdd + C~ = tau~,  H~_rm = h_rm - h_rj h_im / h_ij,  C~_r = (b + g)_r - h_rj (b + g)_i / h_ij,
// over z = all coordinates but j (eq. 11) and the torques of all joints but i, and the law (eq. 12)
//     tau~ = C~ + H~ (Kp (z_des - z) - Kd zd)
// makes zdd = Kp (z_des - z) - Kd zd exactly. (Eq. 20 as printed has a minus in front of H~; with
// eq. 18 that would give q1dd = -(Kp e - Kd q1d), which is unstable, so the sign of eq. 12 is used.)
// When |h_ij| becomes small relative to sqrt(h_ii h_jj) the law (1 / h_ij) is singular
// (recovery_singularity.hpp, the one test the generated kernels apply too).
// The law is the robot's generated failure_recovery_torque_* kernel of the pair (i, j) when its
// table has one; otherwise (hand-written tables) the same equations evaluated here from H and b.
#pragma once

#include "runtime/control/controller.hpp"
#include "runtime/control/recovery_singularity.hpp"

#include <vector>

namespace recoverdyn::runtime {

struct RecoveryGains {
  int failed_joint = 0;      // i
  int sacrificed_joint = 1;  // j
  // Per z coordinate, in the order of z = all coordinates except j (ascending index).
  Vector kp, kd, z_set_point;
  // Singular when |h_ij| < threshold * sqrt(h_ii h_jj) (a scale-free measure of the coupling).
  double singular_threshold = default_recovery_singular_threshold;
};

class RecoveryController : public Controller {
 public:
  RecoveryController(const RobotModel& model, RecoveryGains gains);
  std::string description() const override;
  ControlResult compute(double t, const Vector& q, const Vector& qd, Vector& tau) const override;
  const std::vector<int>& z_indices() const { return z_; }
  // True when compute() calls the robot's generated eq. (12) kernel.
  bool uses_generated_kernel() const { return kernel_ != nullptr; }
  const RecoveryGains& gains() const { return gains_; }

 private:
  const RobotModel& model_;
  RecoveryGains gains_;
  std::vector<int> z_;  // coordinates in z
  std::vector<int> rows_;  // equations kept (all but i) = joints whose torques are commanded
  const RecoveryKernels* kernel_ = nullptr;  // the generated law of (i, j), if any

  ControlResult singular_result(const Vector& q) const;
};

}  // namespace recoverdyn::runtime
