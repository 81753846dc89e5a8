// The exact partials of `recoverdyn evaluate --derivatives` (generator/cli/dynamics_derivatives.hpp)
// against central differences of the value evaluation (`evaluate`'s own H, C qd, g, springs and
// dampers: the recursions or the symbolic model on a tape), dqdd/dtau H = I, and the structure of
// paper 1 Fig. 2's robot at rest: C(q, qd) qd is quadratic in qd, so dtau/dqd = 0 at qd = 0, and
// without gravity dtau/dq = dg/dq = 0 at qd = qdd = 0; dtau/dqd = 2 C with the Christoffel form.
#include "tests/dynamics/robot_files.hpp"

#include "generator/cli/dynamics_derivatives.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <functional>
#include <memory>
#include <random>
#include <string>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

MatrixXd to_matrix(const Matrix& m) {
  MatrixXd out(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.empty() ? 0 : m[0].size()));
  for (Eigen::Index i = 0; i < out.rows(); ++i)
    for (Eigen::Index j = 0; j < out.cols(); ++j) out(i, j) = m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return out;
}
VectorXd to_vector(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }

// tau = H qdd + C qd + g + spring + damper from `evaluate`'s value path.
struct ValueModel {
  std::unique_ptr<RecursiveEvaluator> recursive;
  std::unique_ptr<SymbolicDynamics> symbolic;
  std::unique_ptr<DynamicsEvaluator> evaluator;
  explicit ValueModel(const RobotDescription& robot) {
    if (recursive_evaluation_applies(robot)) {
      recursive = std::make_unique<RecursiveEvaluator>(robot);
    } else {
      symbolic = std::make_unique<SymbolicDynamics>(derive_dynamics(robot, DerivationOptions{false}));
      evaluator = std::make_unique<DynamicsEvaluator>(*symbolic);
    }
  }
  NumericDynamics at(const std::vector<double>& q, const std::vector<double>& qd) const {
    return recursive ? recursive->evaluate(q, qd) : evaluator->evaluate(q, qd);
  }
  // Generalized forces without the H qdd term.
  VectorXd rest(const NumericDynamics& r) const {
    VectorXd h = to_vector(r.bias);
    if (r.gravity) h += to_vector(*r.gravity);
    if (r.spring_force) h += to_vector(*r.spring_force) + to_vector(*r.damping_force);
    return h;
  }
  VectorXd tau(const std::vector<double>& q, const std::vector<double>& qd, const std::vector<double>& qdd) const {
    const NumericDynamics r = at(q, qd);
    return to_matrix(r.H) * to_vector(qdd) + rest(r);
  }
  VectorXd qdd(const std::vector<double>& q, const std::vector<double>& qd, const std::vector<double>& tau) const {
    const NumericDynamics r = at(q, qd);
    return to_matrix(r.H).llt().solve(to_vector(tau) - rest(r));
  }
};

// Central differences of f along every entry of x, step `relative` max(1, |x_k|). The step per
// variable: q enters through sines and cosines (1e-5: truncation ~1e-10, round-off ~1e-11); tau
// and qd enter linearly and quadratically (dampers: linearly), where a central difference has no
// truncation error at all, so a long step keeps the round-off of stiff springs (np2015: H^-1
// against forces ~1e3) out of the quotient.
constexpr double kAngleStep = 1e-5, kRateStep = 1e-2, kForceStep = 1e-1;
MatrixXd central_differences(const std::function<VectorXd(const std::vector<double>&)>& f, const std::vector<double>& x,
                             double relative) {
  MatrixXd J;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double h = relative * std::max(1.0, std::abs(x[k]));
    std::vector<double> plus = x, minus = x;
    plus[k] += h;
    minus[k] -= h;
    const VectorXd d = (f(plus) - f(minus)) / (2 * h);
    if (k == 0) J.resize(d.size(), static_cast<Eigen::Index>(x.size()));
    J.col(static_cast<Eigen::Index>(k)) = d;
  }
  return J;
}

void check_relative(const Matrix& exact, const MatrixXd& differences, const std::string& what) {
  const MatrixXd a = to_matrix(exact);
  const double scale = std::max({a.cwiseAbs().maxCoeff(), differences.cwiseAbs().maxCoeff(), 1e-300});
  INFO(what << "\nexact\n" << a << "\ndifferences\n" << differences);
  CHECK((a - differences).cwiseAbs().maxCoeff() <= 1e-7 * scale);
}

RobotDescription robot_named(const std::string& name) {
  return read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name + ".yaml");
}

}  // namespace

TEST_CASE("evaluate --derivatives agrees with central differences of the values", "[derivatives]") {
  // Every robot (rigid chains and trees: the Newton-Euler bindings; flexible joints and moving
  // bases: the Lagrangian tape), and the floating-base test robots.
  const std::string file = GENERATE(from_range(testing::all_dynamics_test_robots()));
  INFO(file);
  const RobotDescription robot = read_robot_description(file);
  const DynamicsDerivatives derivatives(robot);
  const ValueModel values(robot);
  const std::size_t n = derivatives.dof();
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(-1.5, 1.5);
  std::vector<double> q(n), qd(n), qdd(n), tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = angle(rng);
    qd[i] = unit(rng);
    qdd[i] = unit(rng);
    tau[i] = unit(rng);
  }
  const InverseDynamicsDerivatives id = derivatives.inverse(q, qd, qdd);
  const VectorXd tau_value = values.tau(q, qd, qdd);
  CHECK((to_vector(id.tau) - tau_value).norm() <= 1e-10 * std::max(1.0, tau_value.norm()));
  check_relative(id.dtau_dq, central_differences([&](const std::vector<double>& x) { return values.tau(x, qd, qdd); }, q, kAngleStep), "dtau_dq");
  check_relative(id.dtau_dqd, central_differences([&](const std::vector<double>& x) { return values.tau(q, x, qdd); }, qd, kRateStep), "dtau_dqd");

  const ForwardDynamicsDerivatives fd = derivatives.forward(q, qd, tau);
  CHECK((to_vector(fd.qdd) - values.qdd(q, qd, tau)).norm() <= 1e-9 * std::max(1.0, to_vector(fd.qdd).norm()));
  check_relative(fd.dqdd_dq, central_differences([&](const std::vector<double>& x) { return values.qdd(x, qd, tau); }, q, kAngleStep), "dqdd_dq");
  check_relative(fd.dqdd_dqd, central_differences([&](const std::vector<double>& x) { return values.qdd(q, x, tau); }, qd, kRateStep), "dqdd_dqd");
  check_relative(fd.dqdd_dtau, central_differences([&](const std::vector<double>& x) { return values.qdd(q, qd, x); }, tau, kForceStep), "dqdd_dtau");
  // dqdd/dtau = H^-1: the product is the identity to round-off (scaled by H's condition).
  const MatrixXd H = to_matrix(id.H);
  const double condition = H.norm() * to_matrix(fd.dqdd_dtau).norm();
  CHECK((to_matrix(fd.dqdd_dtau) * H - MatrixXd::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)))
            .cwiseAbs().maxCoeff() <= 1e-14 * condition);
}

TEST_CASE("paper 1 Fig. 2 at rest: no velocity or configuration partials without gravity", "[derivatives]") {
  const RobotDescription robot = robot_named("pd1991_fixed_2link");
  REQUIRE_FALSE(robot.gravity.has_value());
  const DynamicsDerivatives derivatives(robot);
  for (double q2 : {0.0, 0.4, 2.3, -1.1}) {
    const std::vector<double> q{0.7, q2}, zero(2, 0.0);
    // C qd is quadratic in qd: its qd-derivative vanishes at qd = 0, whatever qdd.
    const InverseDynamicsDerivatives accelerated = derivatives.inverse(q, zero, {0.3, -0.8});
    CHECK(to_matrix(accelerated.dtau_dqd).cwiseAbs().maxCoeff() == 0.0);
    // At qd = qdd = 0 only g(q) could depend on q; in space it is absent.
    const InverseDynamicsDerivatives rest = derivatives.inverse(q, zero, zero);
    CHECK(to_matrix(rest.dtau_dq).cwiseAbs().maxCoeff() == 0.0);
    CHECK(to_matrix(rest.dtau_dqd).cwiseAbs().maxCoeff() == 0.0);
    // With qdd != 0 the q-derivative is dH/dq qdd, not zero (H depends on q2 through c2;
    // dH/dq2 = 0 at q2 = 0).
    if (q2 != 0.0) CHECK(to_matrix(accelerated.dtau_dq).cwiseAbs().maxCoeff() > 0.1);
  }
}

// With the Christoffel form c_ijk = c_ikj (paper 1 eq. 8) the velocity terms are
// (C qd)_i = sum_jk c_ijk qd_j qd_k, so d(C qd)_i/dqd_m = 2 sum_k c_imk qd_k = 2 C_im: dtau/dqd is
// exactly twice the Coriolis matrix for a Lagrangian chain without dampers (fixed base; free-
// floating at zero momentum, whose reduced dynamics is the Lagrangian of H*). The symbolic C is
// evaluated from its canonical form, the partials from the recursions.
TEST_CASE("dtau/dqd is twice the Coriolis matrix on the paper 1 robots", "[derivatives]") {
  for (const char* name : {"pd1991_fixed_2link", "pd1991_free_floating"}) {
    INFO(name);
    const RobotDescription robot = robot_named(name);
    const SymbolicDynamics symbolic = derive_dynamics(robot);
    const DynamicsDerivatives derivatives(robot);
    const std::vector<double> q{0.9, -2.1}, qd{0.7, 1.3};
    GiNaC::exmap at;
    for (std::size_t i = 0; i < symbolic.coordinates.size(); ++i) {
      const Coordinate& c = symbolic.coordinates[i];
      at[c.c] = std::cos(q[i]);
      at[c.s] = std::sin(q[i]);
      at[c.q] = q[i];
      at[c.qd] = qd[i];
    }
    for (const auto& s : robot.symbol_order) at[robot.symbols.at(s)] = robot.symbol_defaults.at(s);
    const InverseDynamicsDerivatives id = derivatives.inverse(q, qd, {0.2, -0.5});
    for (unsigned i = 0; i < 2; ++i)
      for (unsigned m = 0; m < 2; ++m) {
        const double C = GiNaC::ex_to<GiNaC::numeric>(symbolic.velocity.coriolis(i, m).subs(at).evalf()).to_double();
        CHECK(std::abs(id.dtau_dqd[i][m] - 2 * C) <= 1e-12 * std::max(1.0, std::abs(C)));
      }
  }
}
