// Long chains through the symbolic model's numeric path (the one `recoverdyn evaluate` takes for
// models the recursions do not cover; recursive_evaluation_test.cpp checks the recursive one):
// the model derived without the Christoffel symbols (DerivationOptions{false}) and C(q, qd) qd
// differentiated on the tape, against the independent Newton-Euler reference
// (tests/support/reference_dynamics), for 12-link planar chains on a fixed base in a gravity
// field and on a free-floating base. The Christoffel-symbol path gives the same numbers on the
// paper robots (same bias to round-off).
#include "tests/dynamics/robot_files.hpp"
#include "tests/support/reference_dynamics.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kRelative = 1e-10;

std::string chain_path(const std::string& name) {
  return std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/long_chains/" + name + ".yaml";
}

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

}  // namespace

TEST_CASE("12-link planar chains: evaluate agrees with the independent reference to 1e-10", "[independent][long]") {
  for (const char* name : {"planar12_fixed", "planar12_free_floating"}) {
    DYNAMIC_SECTION(name) {
      const RobotDescription robot = read_robot_description(chain_path(name));
      const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
      REQUIRE_FALSE(d.christoffel_terms);
      const DynamicsEvaluator evaluator(d);
      const reference::ReferenceModel ref(reference::numeric_robot(robot));
      const std::size_t n = d.dof();
      REQUIRE(n == 12);
      std::mt19937 rng(1991);
      std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5);
      for (int sample = 0; sample < 10; ++sample) {
        VectorXd q(static_cast<Eigen::Index>(n)), qd(static_cast<Eigen::Index>(n));
        for (Eigen::Index i = 0; i < q.size(); ++i) {
          q[i] = angle(rng);
          qd[i] = rate(rng);
        }
        NumericDynamics sym = evaluator.evaluate(std::vector<double>(q.data(), q.data() + n),
                                                 std::vector<double>(qd.data(), qd.data() + n));
        reference::ReferenceDynamics num = ref.evaluate(q, qd);
        INFO("state " << sample);
        const MatrixXd H = to_matrix(sym.H);
        CHECK((H - num.H).norm() <= kRelative * num.H.norm());
        CHECK(close(to_vector(sym.bias), num.bias, num.H.norm() * qd.squaredNorm()));
        CHECK(std::abs(sym.kinetic_energy - 0.5 * qd.dot(num.H * qd)) <= kRelative * num.H.norm() * qd.squaredNorm());
        CHECK(close(to_vector(sym.end_effector), num.end_effector, 1.0));
        if (num.gravity) {
          REQUIRE(sym.gravity.has_value());
          CHECK(close(to_vector(*sym.gravity), *num.gravity, num.H.norm() * 9.81));
        }
        if (robot.base.mode == BaseMode::free_floating) {
          REQUIRE(sym.base_angular_velocity.has_value());
          VectorXd twist(3);
          twist << (*sym.base_linear_velocity)[0], (*sym.base_linear_velocity)[1], (*sym.base_angular_velocity)[0];
          CHECK(close(twist, num.base_twist, qd.norm()));
        }
      }
    }
  }
}

TEST_CASE("Tape-differentiated bias equals the Christoffel-symbol bias on the paper robots", "[long]") {
  for (const auto& file : testing::robot_files()) {
    DYNAMIC_SECTION(std::filesystem::path(file).filename().string()) {
      const RobotDescription robot = read_robot_description(file);
      const SymbolicDynamics full = derive_dynamics(robot);
      const SymbolicDynamics light = derive_dynamics(robot, DerivationOptions{false});
      const DynamicsEvaluator evaluator(light);
      const std::size_t n = full.dof();
      // The symbolic C qd of the full derivation, on its own tape.
      std::vector<GiNaC::symbol> inputs;
      for (const auto& c : full.coordinates) {
        if (c.trigonometric()) {
          inputs.push_back(c.c);
          inputs.push_back(c.s);
        }
        inputs.push_back(c.q);
        inputs.push_back(c.qd);
      }
      for (const auto& p : full.parameter_symbols()) inputs.push_back(p);
      std::vector<GiNaC::ex> bias;
      for (unsigned i = 0; i < n; ++i) bias.push_back(full.velocity.bias(i, 0));
      const ExpressionTape tape(inputs, bias);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5);
      for (int sample = 0; sample < 5; ++sample) {
        std::vector<double> q(n), qd(n), in;
        for (std::size_t i = 0; i < n; ++i) {
          q[i] = angle(rng);
          qd[i] = rate(rng);
          const Coordinate& c = full.coordinates[i];
          if (c.trigonometric()) {
            in.push_back(std::cos(q[i]));
            in.push_back(std::sin(q[i]));
          }
          in.push_back(q[i]);
          in.push_back(qd[i]);
        }
        for (const auto& name : robot.symbol_order)
          in.push_back(GiNaC::ex_to<GiNaC::numeric>(robot.symbol_defaults.at(name).evalf()).to_double());
        const VectorXd expected = to_vector(tape.evaluate(in));
        const NumericDynamics r = evaluator.evaluate(q, qd);
        const double scale = to_matrix(r.H).norm() * to_vector(qd).squaredNorm();
        CHECK(close(to_vector(r.bias), expected, scale));
      }
    }
  }
}
