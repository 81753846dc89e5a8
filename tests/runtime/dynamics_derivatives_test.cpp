// RobotModel's derivatives of the equations of motion (paper 1 eq. 1, paper 2 eqs. 19b-27) for
// every generated robot: the emitted kernels (every robot kind up to 8 coordinates emits them;
// the 12-joint dual arm gets the differenced fallback) against this test's own central
// differences of the value kernels inverse_dynamics, forward_dynamics and gravity; dqdd/dtau H = I;
// dg/dq symmetric; and the runtime's differenced fallback (a table without the kernels) against
// the kernels.
#include "runtime/model/robot_model.hpp"
#include "tests/runtime/runtime_test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

namespace {

using recoverdyn::runtime::Matrix;
using recoverdyn::runtime::RobotModel;
using recoverdyn::runtime::Vector;

// A generic state: no coordinate at a symmetric configuration, every rate nonzero.
Vector state(int n, double a, double b, double c) {
  Vector x(n);
  for (int i = 0; i < n; ++i) x[i] = a * std::sin(b * (i + 1) + c);
  return x;
}

// Central differences with the step chosen per entry (h_k = eps^(1/3) (1 + |x_k|)).
template <class F>
Matrix differences(const Vector& x, const F& f) {
  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  Matrix J(f(x).size(), x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = step * (1.0 + std::abs(x[k]));
    Vector plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    J.col(k) = (f(plus) - f(minus)) / (2 * h);
  }
  return J;
}

// Relative to the largest entry of the reference (at least 1).
double relative_error(const Matrix& a, const Matrix& reference) {
  return (a - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

Vector inverse(const RobotModel& m, const Vector& q, const Vector& qd, const Vector& qdd) {
  Matrix H;
  Vector h;
  m.dynamics(q, qd, H, h);
  return H * qdd + h;
}

}  // namespace

TEST_CASE("dynamics derivatives of every generated robot agree with central differences", "[runtime][derivatives]") {
  for (const auto* table : recoverdyn::generated::builtin_registry().all()) {
    const RobotModel m(*table);
    const int n = m.dof();
    const Vector q = state(n, 0.6, 1.3, 0.4), qd = state(n, 0.5, 0.7, 1.1), qdd = state(n, 0.4, 2.1, 0.2);
    INFO(m.name());
    CHECK(m.has_dynamics_derivatives() == (n <= 8));

    const auto id = m.inverse_dynamics_derivatives(q, qd, qdd);
    CHECK(relative_error(Matrix(id.tau.transpose()), Matrix(inverse(m, q, qd, qdd).transpose())) < 1e-12);
    CHECK(relative_error(id.dtau_dq, differences(q, [&](const Vector& x) { return inverse(m, x, qd, qdd); })) < 1e-7);
    CHECK(relative_error(id.dtau_dqd, differences(qd, [&](const Vector& x) { return inverse(m, q, x, qdd); })) < 1e-7);

    const Matrix dg = m.gravity_derivative(q);
    CHECK((table->gravity_derivative != nullptr) == m.has_gravity());
    CHECK(relative_error(dg, differences(q, [&](const Vector& x) { return m.gravity(x); })) < 1e-7);
    CHECK(relative_error(dg, dg.transpose()) < 1e-12);

    const Vector tau = inverse(m, q, qd, qdd);
    const auto fd = m.forward_dynamics_derivatives(q, qd, tau);
    REQUIRE(fd.has_value());
    CHECK(relative_error(Matrix(fd->qdd.transpose()), Matrix(qdd.transpose())) < 1e-9);
    auto forward = [&](const Vector& x, const Vector& xd, const Vector& t) { return *m.forward_dynamics(x, xd, t); };
    CHECK(relative_error(fd->dqdd_dq, differences(q, [&](const Vector& x) { return forward(x, qd, tau); })) < 1e-7);
    CHECK(relative_error(fd->dqdd_dqd, differences(qd, [&](const Vector& x) { return forward(q, x, tau); })) < 1e-7);
    CHECK(relative_error(fd->dqdd_dtau, differences(tau, [&](const Vector& x) { return forward(q, qd, x); })) < 1e-7);
    CHECK(relative_error(fd->dqdd_dtau * m.mass_matrix(q), Matrix::Identity(n, n)) < 1e-10);

    recoverdyn::runtime::KernelTable without = *table;
    without.inverse_dynamics_derivatives = nullptr;
    without.forward_dynamics_derivatives = nullptr;
    const RobotModel differenced(without);
    REQUIRE_FALSE(differenced.has_dynamics_derivatives());
    const auto id_fallback = differenced.inverse_dynamics_derivatives(q, qd, qdd);
    CHECK(relative_error(id_fallback.dtau_dq, id.dtau_dq) < 1e-7);
    CHECK(relative_error(id_fallback.dtau_dqd, id.dtau_dqd) < 1e-7);
    const auto fd_fallback = differenced.forward_dynamics_derivatives(q, qd, tau);
    REQUIRE(fd_fallback.has_value());
    CHECK(relative_error(fd_fallback->dqdd_dq, fd->dqdd_dq) < 1e-7);
    CHECK(relative_error(fd_fallback->dqdd_dqd, fd->dqdd_dqd) < 1e-7);
    CHECK(relative_error(fd_fallback->dqdd_dtau, fd->dqdd_dtau) < 1e-12);
  }
}

TEST_CASE("forward_dynamics_derivatives is singular exactly where forward_dynamics is", "[runtime][derivatives]") {
  using recoverdyn::runtime::KernelStatus;
  int singular = 0;
  for (const auto* table : recoverdyn::generated::builtin_registry().all()) {
    if (table->parameter_count == 0 || !table->forward_dynamics_derivatives) continue;
    INFO(table->name);
    const int n = table->dof;
    // Every design parameter 0: where they are the masses and inertias, H = 0 is not definite.
    const std::vector<double> zero(table->parameter_count, 0.0);
    const Vector q = state(n, 0.6, 1.3, 0.4), qd = state(n, 0.5, 0.7, 1.1), tau = state(n, 0.4, 2.1, 0.2);
    Vector qdd(n);
    Matrix a = Matrix::Constant(n, n, 7.0), b = a, c = a;
    const KernelStatus value = table->forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data(), zero.data());
    CHECK(table->forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), a.data(), b.data(), c.data(),
                                              zero.data()) == value);
    if (value != KernelStatus::singular) continue;
    ++singular;
    CHECK(a.isZero(0.0));
    CHECK(b.isZero(0.0));
    CHECK(c.isZero(0.0));
  }
  CHECK(singular > 0);
}
