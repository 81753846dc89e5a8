// The recursive evaluation (`recoverdyn evaluate` on rigid fixed and free-floating chains: CRBA
// and Newton-Euler compiled from their bindings, no symbolic H) against the symbolic model on
// every robot it applies to, and against the independent reference dynamics on 12- and
// 30-link planar chains.
#include "tests/dynamics/long_chain_support.hpp"
#include "tests/dynamics/robot_files.hpp"
#include "tests/support/reference_dynamics.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <string>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kRelative = 1e-10;

MatrixXd to_matrix(const std::vector<std::vector<double>>& m) {
  MatrixXd out(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.size()));
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m[i][j];
  return out;
}
VectorXd to_vector(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }
bool close(const VectorXd& a, const VectorXd& b, double scale) {
  return (a - b).norm() <= kRelative * std::max({a.norm(), b.norm(), scale});
}

void random_state(std::mt19937& rng, std::size_t n, std::vector<double>& q, std::vector<double>& qd) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5);
  q.resize(n);
  qd.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = angle(rng);
    qd[i] = rate(rng);
  }
}

// Every quantity of `evaluate` of two evaluations at one state.
void check_same(const NumericDynamics& a, const NumericDynamics& b, const std::vector<double>& qd) {
  const MatrixXd Ha = to_matrix(a.H), Hb = to_matrix(b.H);
  const double h = Hb.norm(), v = to_vector(qd).squaredNorm();
  CHECK(a.coordinates == b.coordinates);
  CHECK((Ha - Hb).norm() <= kRelative * h);
  CHECK(close(to_vector(a.bias), to_vector(b.bias), h * v));
  CHECK(std::abs(a.kinetic_energy - b.kinetic_energy) <= kRelative * h * v);
  CHECK(close(to_vector(a.end_effector), to_vector(b.end_effector), 1.0));
  REQUIRE(a.gravity.has_value() == b.gravity.has_value());
  if (a.gravity) CHECK(close(to_vector(*a.gravity), to_vector(*b.gravity), h * 9.81));
  REQUIRE(a.base_angular_velocity.has_value() == b.base_angular_velocity.has_value());
  if (a.base_angular_velocity) {
    CHECK(close(to_vector(*a.base_angular_velocity), to_vector(*b.base_angular_velocity), to_vector(qd).norm()));
    CHECK(close(to_vector(*a.base_linear_velocity), to_vector(*b.base_linear_velocity), to_vector(qd).norm()));
  }
}

}  // namespace

TEST_CASE("Recursive evaluation equals the symbolic model on every rigid fixed and free-floating robot",
          "[independent][recursive]") {
  int tested = 0;
  for (const auto& file : testing::all_dynamics_test_robots()) {
    const RobotDescription robot = read_robot_description(file);
    if (!recursive_evaluation_applies(robot)) continue;
    ++tested;
    DYNAMIC_SECTION(std::filesystem::path(file).filename().string()) {
      const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
      const DynamicsEvaluator symbolic(d);
      const RecursiveEvaluator recursive(robot);
      REQUIRE(recursive.dof() == d.dof());
      std::mt19937 rng(2024);
      for (int sample = 0; sample < 5; ++sample) {
        std::vector<double> q, qd;
        random_state(rng, d.dof(), q, qd);
        INFO("state " << sample);
        check_same(recursive.evaluate(q, qd), symbolic.evaluate(q, qd), qd);
      }
    }
  }
  CHECK(tested >= 6);
}

TEST_CASE("Recursive evaluation honours design-symbol overrides like the symbolic model", "[recursive]") {
  const RobotDescription robot =
      read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/pd1991_free_floating.yaml");
  REQUIRE_FALSE(robot.symbol_order.empty());
  std::map<std::string, GiNaC::ex> overrides;
  for (const auto& name : robot.symbol_order) overrides[name] = robot.symbol_defaults.at(name) * GiNaC::numeric(3, 2);
  const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
  const DynamicsEvaluator symbolic(d, overrides);
  const RecursiveEvaluator recursive(robot, overrides);
  std::mt19937 rng(5);
  std::vector<double> q, qd;
  random_state(rng, d.dof(), q, qd);
  check_same(recursive.evaluate(q, qd), symbolic.evaluate(q, qd), qd);
  overrides["not_a_symbol"] = 1;
  CHECK_THROWS_AS(RecursiveEvaluator(robot, overrides), std::invalid_argument);
}

TEST_CASE("12- and 30-link planar chains: the recursive evaluation agrees with the independent reference to 1e-10",
          "[independent][long][recursive]") {
  for (int links : {12, 30})
    for (bool free_floating : {false, true}) {
      DYNAMIC_SECTION(links << (free_floating ? " links, free-floating" : " links, fixed in gravity")) {
        const RobotDescription robot = parse_robot_description(testing::planar_chain_yaml(links, free_floating));
        REQUIRE(recursive_evaluation_applies(robot));
        const RecursiveEvaluator evaluator(robot);
        const reference::ReferenceModel ref(reference::numeric_robot(robot));
        const std::size_t n = evaluator.dof();
        REQUIRE(n == static_cast<std::size_t>(links));
        std::mt19937 rng(1991);
        for (int sample = 0; sample < 5; ++sample) {
          std::vector<double> q, qd;
          random_state(rng, n, q, qd);
          const NumericDynamics r = evaluator.evaluate(q, qd);
          const reference::ReferenceDynamics num = ref.evaluate(to_vector(q), to_vector(qd));
          INFO("state " << sample);
          const double h = num.H.norm(), v = to_vector(qd).squaredNorm();
          CHECK((to_matrix(r.H) - num.H).norm() <= kRelative * h);
          CHECK(close(to_vector(r.bias), num.bias, h * v));
          CHECK(std::abs(r.kinetic_energy - 0.5 * to_vector(qd).dot(num.H * to_vector(qd))) <= kRelative * h * v);
          CHECK(close(to_vector(r.end_effector), num.end_effector, 1.0));
          REQUIRE(r.gravity.has_value() == num.gravity.has_value());
          if (num.gravity) CHECK(close(to_vector(*r.gravity), *num.gravity, h * 9.81));
          if (free_floating) {
            REQUIRE(r.base_angular_velocity.has_value());
            VectorXd twist(3);
            twist << (*r.base_linear_velocity)[0], (*r.base_linear_velocity)[1], (*r.base_angular_velocity)[0];
            CHECK(close(twist, num.base_twist, to_vector(qd).norm()));
          }
        }
      }
    }
}
