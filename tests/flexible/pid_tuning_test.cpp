// Model-based motor PID gains (paper 2 eqs. 35-39, `recoverdyn tune`) checked independently:
// - pole placement: the single-joint closed loop built from the plant I_e th_dd + b_e th_d = n tau_m
//   (35a-35c, theta_m = q) and the PID law (34) has exactly the poles -a, -w, -w of (37) (Eigen's
//   eigenvalues of the closed-loop state matrix, not the coefficient formulas (38));
// - the resonance (39b) is the joint mode of the complete flexible model: the nonzero generalized
//   eigenvalues of (K, H) of the linearized [q; theta_m] dynamics at the same configuration;
// - the paper's gains (40) share the model's pole placement (w = 0.1, a = 5 w): their ratios
//   k_p/k_i and (k_d + b_e/n)/k_p, which do not depend on I_e, agree; I_e itself differs (the
//   paper's implied I_e = 12000 / 2500 kg m^2 are not the Tables 1-2 inertias; docs/errata.md).
#include "generator/analysis/pid_tuning.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <complex>
#include <string>
#include <vector>

using namespace recoverdyn;

namespace {

// SymbolicDynamics refers to its description (d.robot): keep the description alive.
const SymbolicDynamics& paper2_dynamics() {
  static const RobotDescription robot =
      read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/np2015_flexible_planar.yaml");
  static const SymbolicDynamics dynamics = derive_dynamics(robot);
  return dynamics;
}

}  // namespace

TEST_CASE("tune: the PID closed loop of each joint has the poles -a, -w, -w of (37)", "[flexible][tune]") {
  const SymbolicDynamics& d = paper2_dynamics();
  for (double w : {0.1, 0.5}) {
    for (double ratio : {5.0, 8.0}) {
      PidTuningOptions o;
      o.w = w;
      o.a_over_w = ratio;
      o.q = {0.0, 30 * M_PI / 180};
      o.motor_viscous = 1e-4;
      o.link_viscous = 2;
      for (const JointGains& g : tune_motor_pid(d, o)) {
        // State [integral of e, e, e_dot] with e = theta_d - theta at rest (theta_d constant):
        // I_e e_dd = -b_e e_d - n (k_p e + k_d e_d + k_i int e).
        const double n = g.gear_ratio, Ie = g.effective_inertia, be = g.effective_damping;
        CHECK(be == Approx(n * n * o.motor_viscous + o.link_viscous));
        Eigen::Matrix3d A;
        A << 0, 1, 0, 0, 0, 1, -n * g.ki / Ie, -n * g.kp / Ie, -(n * g.kd + be) / Ie;
        Eigen::EigenSolver<Eigen::Matrix3d> es(A);
        std::vector<double> re;
        for (int k = 0; k < 3; ++k) {
          CHECK(std::abs(es.eigenvalues()[k].imag()) < 1e-6 * w);  // a double real pole
          re.push_back(es.eigenvalues()[k].real());
        }
        std::sort(re.begin(), re.end());
        CHECK(re[0] == Approx(-ratio * w).epsilon(1e-9));
        CHECK(re[1] == Approx(-w).epsilon(1e-6));  // double root: sqrt(eps) sensitivity
        CHECK(re[2] == Approx(-w).epsilon(1e-6));
        CHECK(g.resonance_ok == (w < g.resonance / 5));
      }
    }
  }
}

TEST_CASE("tune: the resonance (39b) is the joint mode of the complete flexible model", "[flexible][tune]") {
  const SymbolicDynamics& d = paper2_dynamics();
  PidTuningOptions o;
  o.q = {0.0, 30 * M_PI / 180};
  const std::vector<JointGains> gains = tune_motor_pid(d, o);
  const std::size_t n = gains.size(), dof = d.dof(), offset = dof - 2 * n;
  // Linearization about rest with theta_m = q: M = H(q), K = d(spring force)/dTheta (linear in Theta).
  std::vector<double> q(dof, 0.0), qd(dof, 0.0);
  for (std::size_t i = 0; i < n; ++i) q[offset + i] = q[offset + n + i] = o.q[i];
  DynamicsEvaluator evaluator(d);
  const NumericDynamics rest = evaluator.evaluate(q, qd);
  REQUIRE(rest.spring_force);
  Eigen::MatrixXd M(dof, dof), K(dof, dof);
  for (std::size_t r = 0; r < dof; ++r)
    for (std::size_t c = 0; c < dof; ++c) M(r, c) = rest.H[r][c];
  for (std::size_t c = 0; c < dof; ++c) {
    std::vector<double> moved = q;
    moved[c] += 1e-3;
    const NumericDynamics v = evaluator.evaluate(moved, qd);
    for (std::size_t r = 0; r < dof; ++r) K(r, c) = ((*v.spring_force)[r] - (*rest.spring_force)[r]) / 1e-3;
  }
  CHECK((K - K.transpose()).norm() < 1e-9 * K.norm());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(K, M);
  std::vector<double> omega;
  for (int k = 0; k < modes.eigenvalues().size(); ++k)
    if (modes.eigenvalues()[k] > 1e-6) omega.push_back(std::sqrt(modes.eigenvalues()[k]));
  REQUIRE(omega.size() == n);  // one elastic mode per joint, the rest rigid-body (zero) modes
  std::vector<double> predicted;
  for (const JointGains& g : gains) predicted.push_back(g.resonance);
  std::sort(omega.begin(), omega.end());
  std::sort(predicted.begin(), predicted.end());
  // (39) treats each joint alone; the complete model couples them through the link inertia,
  // which barely matters when n^2 I_m << I_L (here 0.05 against ~10^3 kg m^2).
  for (std::size_t i = 0; i < n; ++i) CHECK(omega[i] == Approx(predicted[i]).epsilon(1e-2));
}

TEST_CASE("tune: the paper's gains (40) have the model's pole placement w = 0.1, a = 5 w", "[flexible][tune]") {
  const SymbolicDynamics& d = paper2_dynamics();
  PidTuningOptions o;  // defaults: w = 0.1 rad/s, a = 5 w
  o.q = {0.0, 30 * M_PI / 180};
  const double paper_kp[2] = {26.4, 5.5}, paper_kd[2] = {167.9, 34.9}, paper_ki[2] = {1.2, 0.25};
  const double paper_be = 5;  // implied by k_d = 167.9, 34.9 instead of 168.0, 35.0
  const std::vector<JointGains> gains = tune_motor_pid(d, o);
  REQUIRE(gains.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const JointGains& g = gains[i];
    // k_p / k_i = (2 a + w) / (a w) and (k_d + b_e / n) / k_p = (a + 2 w) / (2 a w + w^2): I_e cancels.
    CHECK(g.kp / g.ki == Approx(paper_kp[i] / paper_ki[i]).epsilon(5e-3));  // printed to 2-3 digits
    CHECK((g.kd + g.effective_damping / g.gear_ratio) / g.kp ==
          Approx((paper_kd[i] + paper_be / g.gear_ratio) / paper_kp[i]).epsilon(5e-3));
    // Both satisfy the resonance bound (39a) with a wide margin: w = 0.1 << omega_res / 5.
    CHECK(g.resonance_ok);
    CHECK(g.resonance > 5 * 10 * o.w);
  }
  // The one difference: the inertia behind (40), I_e = n k_p / (2 a w + w^2) = 12000 / 2500 kg m^2,
  // is ~9.5x (joint 1) and ~1.9x (joint 2) the complete model's momentum-reduced diagonal inertia
  // at Example 1's initial configuration (1269 / 1322 kg m^2); H*_11 stays below ~1.5e3 kg m^2 for
  // every q2, so no configuration of Tables 1-2 gives joint 1's 12000.
  for (std::size_t i = 0; i < 2; ++i) {
    const double paper_Ie = gains[i].gear_ratio * paper_kp[i] / (2 * 0.5 * 0.1 + 0.01);
    CHECK(paper_Ie > 1.5 * gains[i].effective_inertia);
  }
}
