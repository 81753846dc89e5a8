// Paper 1 controller kernels, through the generated API: the failure-recovery torque of
// eq. (12) applied to the full dynamics gives the commanded error dynamics of the reduced
// system (10)-(11) with zero torque at the failed joint; the singular-configuration status at
// h_ij = 0 (never Inf or NaN); the PD law of eq. (23).
#include "generated/iiwa7_fixed/iiwa7_fixed.hpp"
#include "generated/pd1991_decoupled_axis/pd1991_decoupled_axis.hpp"
#include "generated/pd1991_fixed_2link/pd1991_fixed_2link.hpp"
#include "generated/pd1991_fixed_2link/pd1991_fixed_2link_eigen.hpp"
#include "generated/pd1991_free_floating/pd1991_free_floating.hpp"

#include <Eigen/Core>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

namespace {

// With tau from eq. (12), forward dynamics must give zdd = Kp (z_des - z) - Kd zdot for z = q
// without the sacrificed coordinate (eq. 11), whatever the state.
template <int n, typename Law, typename Forward>
void check_commanded_error_dynamics(int failed, int sacrificed, Law law, Forward forward, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-2.5, 2.5), rate(-1.0, 1.0), gain(1.0, 50.0);
  for (int sample = 0; sample < 5; ++sample) {
    std::array<double, n> q, qd, tau, qdd;
    std::array<double, n - 1> z_des, kp, kd;
    for (int i = 0; i < n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
    }
    for (int i = 0; i < n - 1; ++i) {
      z_des[i] = angle(rng);
      kp[i] = gain(rng);
      kd[i] = gain(rng);
    }
    bool ok = law(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data());
    if (!ok) continue;  // |h_ij| below the threshold at this sample (probability ~0)
    CHECK(tau[failed] == 0.0);
    REQUIRE(forward(q.data(), qd.data(), tau.data(), qdd.data()));
    int k = 0;
    for (int m = 0; m < n; ++m) {
      if (m == sacrificed) continue;
      double commanded = kp[k] * (z_des[k] - q[m]) - kd[k] * qd[m];
      INFO("failed " << failed << " sacrificed " << sacrificed << " coordinate " << m);
      CHECK(std::fabs(qdd[m] - commanded) <= 1e-8 * std::max(1.0, std::fabs(commanded)));
      ++k;
    }
  }
}

}  // namespace

TEST_CASE("failure-recovery torque (eq. 12) yields the commanded reduced error dynamics", "[codegen]") {
  std::mt19937_64 rng(7);
  namespace f2 = recoverdyn::generated::pd1991_fixed_2link;
  check_commanded_error_dynamics<2>(
      0, 1,
      [](auto... a) { return f2::failure_recovery_torque_failed_q1_sacrificed_q2(a...) == f2::Status::ok; },
      [](auto... a) { return f2::forward_dynamics(a...) == f2::Status::ok; }, rng);
  check_commanded_error_dynamics<2>(
      1, 0,
      [](auto... a) { return f2::failure_recovery_torque_failed_q2_sacrificed_q1(a...) == f2::Status::ok; },
      [](auto... a) { return f2::forward_dynamics(a...) == f2::Status::ok; }, rng);
  namespace ff = recoverdyn::generated::pd1991_free_floating;
  check_commanded_error_dynamics<2>(
      1, 0,
      [](auto... a) { return ff::failure_recovery_torque_failed_q2_sacrificed_q1(a...) == ff::Status::ok; },
      [](auto... a) { return ff::forward_dynamics(a...) == ff::Status::ok; }, rng);
  namespace iiwa = recoverdyn::generated::iiwa7_fixed;
  check_commanded_error_dynamics<7>(
      3, 5,
      [](auto... a) { return iiwa::failure_recovery_torque_failed_q4_sacrificed_q6(a...) == iiwa::Status::ok; },
      [](auto... a) { return iiwa::forward_dynamics(a...) == iiwa::Status::ok; }, rng);
}

TEST_CASE("reduced dynamics H~, C~ of eqs. (9)-(11) match paper 1 eq. (19) for the 2-link arm", "[codegen]") {
  namespace f2 = recoverdyn::generated::pd1991_fixed_2link;
  const double q[2] = {0.3, -0.7}, qd[2] = {0.4, 0.9};
  double H[4], Ht[1], Ct[1];
  f2::mass_matrix(q, H);
  REQUIRE(f2::reduced_dynamics_failed_q1_sacrificed_q2(q, qd, Ht, Ct) == f2::Status::ok);
  // Eq. (19): H~ = (h12^2 - h11 h22) / h12 (tau~ is the torque of the working joint 2).
  const double expected = (H[1] * H[1] - H[0] * H[3]) / H[1];
  CHECK(std::fabs(Ht[0] - expected) <= 1e-12 * std::fabs(expected));
}

TEST_CASE("failure-recovery kernels return the singular status at h_ij = 0, never Inf or NaN", "[codegen]") {
  namespace f2 = recoverdyn::generated::pd1991_fixed_2link;
  // h12(q2) changes sign on [0, pi] for the Table I values: bisect to its root.
  auto h12 = [](double q2) {
    double q[2] = {0.0, q2}, H[4];
    f2::mass_matrix(q, H);
    return H[1];
  };
  double lo = 0.0, hi = 3.14159;
  REQUIRE(h12(lo) * h12(hi) < 0);
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (h12(lo) * h12(mid) <= 0 ? hi : lo) = mid;
  }
  const double q[2] = {0.4, lo}, qd[2] = {0.1, -0.2}, z_des[1] = {1.0}, kp[1] = {10.0}, kd[1] = {5.0};
  REQUIRE(std::fabs(h12(lo)) < 1e-12);
  double tau[2] = {7.0, 7.0}, Ht[1], Ct[1];
  CHECK(f2::failure_recovery_torque_failed_q1_sacrificed_q2(q, qd, z_des, kp, kd, tau) == f2::Status::singular);
  CHECK(tau[0] == 0.0);
  CHECK(tau[1] == 0.0);
  CHECK(f2::reduced_dynamics_failed_q1_sacrificed_q2(q, qd, Ht, Ct) == f2::Status::singular);
  CHECK(std::isfinite(Ht[0]));
  CHECK(std::isfinite(Ct[0]));
  // Away from the root the same law is regular.
  const double q_regular[2] = {0.4, 0.2};
  CHECK(f2::failure_recovery_torque_failed_q1_sacrificed_q2(q_regular, qd, z_des, kp, kd, tau) == f2::Status::ok);

  // Paper 1 Fig. 1 arm: h12 = 0 identically at the default (decoupled) parameters, so the kernel
  // (kept because the lateral offsets d2, d3 are design symbols) is singular everywhere...
  namespace axis = recoverdyn::generated::pd1991_decoupled_axis;
  const double q3[3] = {0.1, 0.7, -0.4}, qd3[3] = {0.2, 0.1, 0.3}, z3[2] = {0.5, 0.1}, kp3[2] = {4, 4}, kd3[2] = {2, 2};
  double tau3[3];
  CHECK(axis::failure_recovery_torque_failed_q1_sacrificed_q2(q3, qd3, z3, kp3, kd3, tau3) == axis::Status::singular);
  // ...and regular once a lateral CM offset couples the axes.
  axis::Parameters coupled;
  coupled.d2 = 0.05;
  CHECK(axis::failure_recovery_torque_failed_q1_sacrificed_q2(q3, qd3, z3, kp3, kd3, tau3, coupled) == axis::Status::ok);
}

TEST_CASE("PD failure-recovery law of eq. (23)", "[codegen]") {
  namespace ff = recoverdyn::generated::pd1991_free_floating;
  const double q[2] = {-2.342, 2.346}, qd[2] = {0.1, -0.3};
  double tau[2] = {9, 9};
  ff::pd_failure_recovery_torque_failed_q2_acting_q1(q, qd, 0.0, 50.0, 45.0, tau);
  CHECK(tau[0] == Approx(50.0 * (0.0 - q[1]) - 45.0 * qd[1]));
  CHECK(tau[1] == 0.0);
}

TEST_CASE("std::array and Eigen overloads and Parameters", "[codegen]") {
  namespace f2 = recoverdyn::generated::pd1991_fixed_2link;
  std::array<double, 2> q{0.2, 0.5};
  std::array<double, 4> H{};
  f2::mass_matrix(q, H);
  Eigen::Matrix<double, 2, 1> qe(0.2, 0.5);
  Eigen::Matrix<double, 2, 2, Eigen::RowMajor> He;
  f2::mass_matrix(qe, He);
  for (int i = 0; i < 4; ++i) CHECK(He.data()[i] == H[i]);
  // A heavier second link changes H: symbolic parameters are runtime fields.
  f2::Parameters heavy;
  heavy.m2 = 6.0;
  std::array<double, 4> H_heavy{};
  f2::mass_matrix(q, H_heavy, heavy);
  CHECK(H_heavy[3] > H[3]);
}
