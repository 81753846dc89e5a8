// The numeric support code the generator emits into every kernel source
// (generator/codegen/support/*.inc), compiled here as the C++ it is and checked against Eigen:
// the L D L^T solve, the elimination of a free-floating base (planar and spatial), the reduced
// inertia derivative, the Christoffel symbols, and the failure-recovery reduction with its
// relative singular test. The same text is what the generator embeds (checked byte for byte).
#include "generator/codegen/numeric_blocks.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace support_fixed {
constexpr int dof = 3;
enum class Status { ok = 0, singular = 1 };
#include "generator/codegen/support/christoffel.inc"
#include "generator/codegen/support/failure_recovery.inc"
#include "generator/codegen/support/ldlt.inc"
}  // namespace support_fixed

namespace support_tree {
#include "generator/codegen/support/tree_ltdl.inc"
}  // namespace support_tree

namespace support_spatial {
constexpr int dof = 2;
constexpr int base_dim = 6;
constexpr int full_dim = base_dim + dof;
#include "generator/codegen/support/eliminate_base.inc"
#include "generator/codegen/support/base_definite.inc"
#include "generator/codegen/support/base_inverse.inc"
}  // namespace support_spatial

namespace support_planar {
constexpr int dof = 2;
constexpr int base_dim = 3;
constexpr int full_dim = base_dim + dof;
#include "generator/codegen/support/eliminate_base.inc"
#include "generator/codegen/support/base_definite.inc"
#include "generator/codegen/support/base_inverse.inc"
}  // namespace support_planar

namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMatrix random_spd(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RowMatrix A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(rng);
  return A * A.transpose() + n * RowMatrix::Identity(n, n);
}

// A physical floating-base inertia: the base block [M 1, -M [c]x; M [c]x, A] (spatial) of a
// rigid body with CM c, plus joint columns and a positive definite joint block.
template <int base_dim, int dof>
RowMatrix floating_inertia(std::mt19937_64& rng) {
  constexpr int full = base_dim + dof;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RowMatrix Hf = RowMatrix::Zero(full, full);
  const double M = 3.0;
  const Eigen::Vector3d c(u(rng), u(rng), u(rng));
  Eigen::Matrix3d cx;
  cx << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  const Eigen::Matrix3d Icm = Eigen::Matrix3d::Identity() * 2.0 + Eigen::Matrix3d::Constant(0.1);
  if (base_dim == 6) {
    Hf.block(0, 0, 3, 3) = M * Eigen::Matrix3d::Identity();
    Hf.block(0, 3, 3, 3) = -M * cx;
    Hf.block(3, 0, 3, 3) = M * cx;
    Hf.block(3, 3, 3, 3) = Icm - M * cx * cx;
  } else {
    Hf(0, 0) = Hf(1, 1) = M;
    Hf(0, 2) = Hf(2, 0) = -M * c.y();
    Hf(1, 2) = Hf(2, 1) = M * c.x();
    Hf(2, 2) = 2.0 + M * (c.x() * c.x() + c.y() * c.y());
  }
  RowMatrix coupling(base_dim, dof);
  for (int i = 0; i < base_dim; ++i)
    for (int j = 0; j < dof; ++j) coupling(i, j) = 0.3 * u(rng);
  Hf.block(0, base_dim, base_dim, dof) = coupling;
  Hf.block(base_dim, 0, dof, base_dim) = coupling.transpose();
  const RowMatrix Hbb = Hf.topLeftCorner(base_dim, base_dim);
  Hf.bottomRightCorner(dof, dof) = random_spd(dof, rng) + coupling.transpose() * Hbb.inverse() * coupling;
  return Hf;
}

template <int base_dim, int dof, typename Eliminate>
void check_elimination(Eliminate eliminate, std::mt19937_64& rng) {
  const RowMatrix Hf = floating_inertia<base_dim, dof>(rng);
  RowMatrix X(base_dim, dof), H(dof, dof);
  REQUIRE(eliminate(Hf.data(), X.data(), H.data()));
  const RowMatrix Hbb = Hf.topLeftCorner(base_dim, base_dim), Hbq = Hf.topRightCorner(base_dim, dof);
  const RowMatrix X_expected = Hbb.ldlt().solve(Hbq);
  const RowMatrix H_expected = Hf.bottomRightCorner(dof, dof) - Hbq.transpose() * X_expected;
  CHECK((X - X_expected).norm() <= 1e-12 * (1 + X_expected.norm()));
  CHECK((H - H_expected).norm() <= 1e-12 * (1 + H_expected.norm()));
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("support code: L D L^T factors and solves a positive definite system, refuses an indefinite one",
          "[codegen][support]") {
  std::mt19937_64 rng(3);
  RowMatrix A = random_spd(3, rng);
  Eigen::Vector3d b(0.3, -1.2, 2.0), x = b;
  RowMatrix LD = A;
  REQUIRE(support_fixed::ldlt_factor<3>(LD.data()));
  support_fixed::ldlt_solve<3>(LD.data(), x.data());
  CHECK((A * x - b).norm() <= 1e-12 * b.norm());
  RowMatrix indefinite = A;
  indefinite(2, 2) = -1.0;
  CHECK_FALSE(support_fixed::ldlt_factor<3>(indefinite.data()));
}

TEST_CASE("support code: the tree L^T D L solves a tree-sparse system and touches nothing between branches",
          "[codegen][support]") {
  // Rows 0-1-2 (arm A) and 3-4 (arm B) on a common root, and 5 on row 1 (a finger): H_ik = 0
  // unless one row is the other's ancestor. The zeros hold a marker the factorization must not read.
  constexpr int n = 6;
  const int lambda[n] = {-1, 0, 1, -1, 3, 1};
  auto ancestor = [&](int a, int b) {
    for (int r = b; r >= 0; r = lambda[r])
      if (r == a) return true;
    return false;
  };
  std::mt19937_64 rng(5);
  RowMatrix A = random_spd(n, rng);
  // Project onto the tree pattern by building H = L^T D L from a random tree-shaped L.
  RowMatrix L = RowMatrix::Identity(n, n), D = RowMatrix::Zero(n, n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < n; ++k) {
    D(k, k) = 1.0 + std::abs(A(k, k));
    for (int i = lambda[k]; i >= 0; i = lambda[i]) L(k, i) = u(rng);
  }
  RowMatrix H = L.transpose() * D * L;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (!ancestor(i, k) && !ancestor(k, i)) {
        CHECK(std::abs(H(i, k)) < 1e-15);  // the tree pattern has no fill-in
        H(i, k) = std::nan("");
      }
  RowMatrix LD = H;
  REQUIRE(support_tree::tree_ltdl_factor<n>(LD.data(), lambda));
  Eigen::Matrix<double, n, 1> b, x;
  b << 0.3, -1.2, 2.0, 0.7, -0.4, 1.1;
  x = b;
  support_tree::tree_ltdl_solve<n>(LD.data(), lambda, x.data());
  RowMatrix dense = H;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
      if (std::isnan(dense(i, k))) dense(i, k) = 0.0;
  CHECK((dense * x - b).norm() <= 1e-12 * b.norm());
  for (int k = 0; k < n; ++k) {
    CHECK(std::abs(LD(k, k) - D(k, k)) <= 1e-12 * D(k, k));
    for (int i = lambda[k]; i >= 0; i = lambda[i]) CHECK(std::abs(LD(k, i) - L(k, i)) <= 1e-12);
  }
  RowMatrix indefinite = dense;
  indefinite(4, 4) = -1.0;
  CHECK_FALSE(support_tree::tree_ltdl_factor<n>(indefinite.data(), lambda));
}

TEST_CASE("support code: the free-floating base elimination is the Schur complement", "[codegen][support]") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 3; ++trial) {
    check_elimination<6, 2>(support_spatial::eliminate_base, rng);
    check_elimination<3, 2>(support_planar::eliminate_base, rng);
  }
  // A massless base is refused, with zeros.
  RowMatrix Hf = RowMatrix::Zero(support_spatial::full_dim, support_spatial::full_dim);
  RowMatrix X(6, 2), H(2, 2);
  CHECK_FALSE(support_spatial::eliminate_base(Hf.data(), X.data(), H.data()));
  CHECK(H.isZero(0.0));
}

TEST_CASE("support code: base_solve inverts H_bb and the reduced inertia derivative matches differences",
          "[codegen][support]") {
  std::mt19937_64 rng(11);
  const RowMatrix Hf = floating_inertia<6, 2>(rng);
  support_spatial::BaseInverse inverse;
  REQUIRE(support_spatial::base_inverse(Hf.data(), inverse));
  Eigen::Matrix<double, 6, 1> rhs, x;
  rhs << 1, -2, 0.5, 0.3, 0.7, -0.1;
  support_spatial::base_solve(inverse, rhs.data(), x.data());
  CHECK((Hf.topLeftCorner(6, 6) * x - rhs).norm() <= 1e-12 * rhs.norm());
  // d(H*)/ds along Hf(s) = Hf + s dHf: central difference of the Schur complement.
  const RowMatrix dHf = floating_inertia<6, 2>(rng) * 0.1;
  RowMatrix X(6, 2), H(2, 2), dH(2, 2), Hp(2, 2), Hm(2, 2), Xs(6, 2);
  REQUIRE(support_spatial::eliminate_base(Hf.data(), X.data(), H.data()));
  support_spatial::reduced_inertia_derivative(dHf.data(), X.data(), dH.data());
  const double h = 1e-6;
  const RowMatrix plus = Hf + h * dHf, minus = Hf - h * dHf;
  REQUIRE(support_spatial::eliminate_base(plus.data(), Xs.data(), Hp.data()));
  REQUIRE(support_spatial::eliminate_base(minus.data(), Xs.data(), Hm.data()));
  CHECK((dH - (Hp - Hm) / (2 * h)).norm() <= 1e-6 * (1 + dH.norm()));
}

TEST_CASE("support code: Christoffel symbols of the first kind from inertia derivatives", "[codegen][support]") {
  double dH[27];
  for (int k = 0; k < 27; ++k) dH[k] = 0.1 * (k % 7) - 0.2;
  double gamma[27];
  support_fixed::christoffel_from_derivatives(dH, gamma);
  auto d = [&](int k, int i, int j) { return dH[k * 9 + i * 3 + j]; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) CHECK(gamma[(i * 3 + j) * 3 + k] == 0.5 * (d(k, i, j) + d(j, i, k) - d(i, j, k)));
}

TEST_CASE("support code: failure recovery (paper 1 eqs. 9-12) and its relative singular test",
          "[codegen][support]") {
  using support_fixed::Status;
  std::mt19937_64 rng(13);
  RowMatrix H = random_spd(3, rng);
  const Eigen::Vector3d h(0.2, -0.4, 0.1), q(0.1, 0.2, 0.3), qd(-0.1, 0.0, 0.2);
  const double z_des[2] = {0.5, -0.5}, kp[2] = {4, 9}, kd[2] = {2, 3};
  const int failed = 0, sacrificed = 1;
  Eigen::Vector3d tau;
  REQUIRE(support_fixed::failure_recovery_law(failed, sacrificed, q.data(), qd.data(), H.data(), h.data(), z_des, kp, kd,
                                              1e-3, tau.data()) == Status::ok);
  CHECK(tau[failed] == 0.0);
  // Applied to H qdd + h = tau, the working coordinates z = (q1, q3) follow the commanded dynamics.
  const Eigen::Vector3d qdd = H.ldlt().solve(tau - h);
  CHECK(std::fabs(qdd[0] - (kp[0] * (z_des[0] - q[0]) - kd[0] * qd[0])) <= 1e-10);
  CHECK(std::fabs(qdd[2] - (kp[1] * (z_des[1] - q[2]) - kd[1] * qd[2])) <= 1e-10);
  // The test is relative: |h_ij| against threshold sqrt(|h_ii h_jj|), whatever the units of H.
  const double scale = std::sqrt(std::fabs(H(failed, failed) * H(sacrificed, sacrificed)));
  for (double unit : {1e-6, 1.0, 1e6}) {
    RowMatrix Hu = H * unit;
    Hu(failed, sacrificed) = Hu(sacrificed, failed) = 0.9e-3 * scale * unit;
    double Ht[4], Ct[2];
    CHECK(support_fixed::reduce_failed_joint(failed, sacrificed, Hu.data(), h.data(), 1e-3, Ht, Ct) == Status::singular);
    CHECK(Ht[0] == 0.0);
    Hu(failed, sacrificed) = Hu(sacrificed, failed) = 1.1e-3 * scale * unit;
    CHECK(support_fixed::reduce_failed_joint(failed, sacrificed, Hu.data(), h.data(), 1e-3, Ht, Ct) == Status::ok);
  }
}

TEST_CASE("support code: the generator emits these files byte for byte", "[codegen][support]") {
  const std::string dir = std::string(RECOVERDYN_SOURCE_DIR) + "/generator/codegen/support/";
  CHECK(recoverdyn::codegen::ldlt_source() == read(dir + "ldlt.inc"));
  CHECK(recoverdyn::codegen::tree_ltdl_source() == read(dir + "tree_ltdl.inc"));
  CHECK(recoverdyn::codegen::christoffel_source() == read(dir + "christoffel.inc"));
  CHECK(recoverdyn::codegen::failure_recovery_source() == read(dir + "failure_recovery.inc"));
  CHECK(recoverdyn::codegen::base_definite_source() == read(dir + "base_definite.inc"));
  CHECK(recoverdyn::codegen::free_floating_source() ==
        read(dir + "eliminate_base.inc") + read(dir + "base_definite.inc") + "\n" + read(dir + "base_inverse.inc"));
}
