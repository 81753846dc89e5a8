// The hand-written test models are themselves checked against independent formulations before
// the simulator tests rely on them.
#include "tests/runtime/hand_kernels.hpp"

#include "runtime/model/robot_model.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace recoverdyn;
using runtime::Matrix;
using runtime::RobotModel;
using runtime::Vector;

namespace {

Vector random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace

TEST_CASE("free-floating (A2)-(A4) equals the Schur complement of the body-by-body floating model") {
  // Eliminating the base by zero momentum (paper 1 eqs. A2-A4 after [6]) must give exactly the
  // Schur complement H* = Hqq - Hbq^T Hbb^-1 Hbq of the full model with the base twist first,
  // and the base twist -Hbb^-1 Hbq qd, for both the Table I arm and l2 = 0.
  std::mt19937 rng(7);
  for (const runtime::KernelTable* table : {&test::free_floating_table(), &test::free_floating_l2zero_table()}) {
    RobotModel model(*table);
    for (int trial = 0; trial < 20; ++trial) {
      Vector q = random_vector(rng, 2, 3.0), qd = random_vector(rng, 2, 2.0);
      Matrix F(5, 5);
      table->full_mass_matrix(q.data(), F.data(), nullptr);
      Matrix Hbb = F.topLeftCorner(3, 3), Hbq = F.topRightCorner(3, 2), Hqq = F.bottomRightCorner(2, 2);
      Matrix schur = Hqq - Hbq.transpose() * Hbb.ldlt().solve(Hbq);
      CHECK((schur - model.mass_matrix(q)).norm() <= 1e-12 * schur.norm());
      Vector twist = -Hbb.ldlt().solve(Hbq * qd);
      runtime::BaseVelocity v = model.base_velocity(q, qd);
      CHECK(std::abs(twist[2] - v.angular[0]) <= 1e-12 * (1 + qd.norm()));
      CHECK(std::abs(twist[0] - v.linear[0]) <= 1e-12 * (1 + qd.norm()));
      CHECK(std::abs(twist[1] - v.linear[1]) <= 1e-12 * (1 + qd.norm()));
    }
  }
}

TEST_CASE("hand-written biases satisfy the energy identity qd.b = 1/2 qd^T Hdot qd") {
  // For any Lagrangian model qd^T (Hdot - 2C) qd = 0, i.e. qd.b = 1/2 qd^T Hdot qd; Hdot is taken
  // here by a central difference of H along qd.
  std::mt19937 rng(11);
  for (const runtime::KernelTable* table :
       {&test::fixed_2link_table(), &test::free_floating_table(), &test::free_floating_l2zero_table()}) {
    RobotModel model(*table);
    for (int trial = 0; trial < 20; ++trial) {
      Vector q = random_vector(rng, 2, 3.0), qd = random_vector(rng, 2, 2.0);
      const double h = 1e-6;
      Matrix Hdot = (model.mass_matrix(q + h * qd) - model.mass_matrix(q - h * qd)) / (2 * h);
      const double lhs = qd.dot(model.bias(q, qd)), rhs = 0.5 * qd.dot(Hdot * qd);
      CHECK(std::abs(lhs - rhs) <= 1e-7 * (1 + std::abs(rhs)));
    }
  }
}

TEST_CASE("fixed 2-link table is eq. (A1) with Table I values") {
  RobotModel model(test::fixed_2link_table());
  Vector q(2);
  q << 0.3, 0.0;
  Matrix H = model.mass_matrix(q);
  // q2 = 0: h11 = I1 + m1 l1^2 + m2 (l1 + r1)^2 + 2 m2 l2 (l1 + r1) + I2 + m2 l2^2 = 8.333,
  // h12 = m2 l2 (l1 + r1) + I2 + m2 l2^2 = 2.5, h22 = I2 + m2 l2^2 = 1.
  CHECK(H(0, 0) == Approx(8.333).epsilon(1e-12));
  CHECK(H(0, 1) == Approx(2.5).epsilon(1e-12));
  CHECK(H(1, 1) == Approx(1.0).epsilon(1e-12));
}
