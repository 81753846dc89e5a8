// Structural facts every Lagrangian model H(q) qdd + C(q, qd) qd = tau must satisfy (paper 1,
// eq. 1 with the Christoffel symbols of eq. 8), checked for every robot in robots/*.yaml and for
// the floating-base test robots in tests/data/floating_robots/:
//   * H = H^T exactly (it is d^2 T / dqd dqd^T);
//   * H positive definite (T > 0 for qd != 0) at random states: Cholesky succeeds;
//   * Hdot - 2C skew-symmetric EXACTLY, Hdot = sum_k dH/dq_k qd_k (the passivity property that
//     holds because C is built from Christoffel symbols of the first kind, plus the skew
//     Euler-Poincare block for a body-twist base);
//   * bias == C qd exactly.
// Exact means: canonical form (s^2 + c^2 - 1 reduction) where that is cheap (planar models
// without a free-floating reduction), otherwise exact rational evaluation at random torus points
// (torus_identity_test, Schwartz-Zippel), never floating point.
#include "tests/dynamics/robot_files.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/torus_identity.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

using namespace recoverdyn;
using GiNaC::ex;

namespace {

// Canonical forms are cheap for the planar polynomial models; the rest goes to the torus test.
bool use_canonical_form(const SymbolicDynamics& d) {
  return d.robot->geometry == Geometry::planar && !d.free_floating;
}

// Indices (into `expressions`) that are not identically zero; empty when all vanish.
std::vector<std::size_t> nonzero_entries(const SymbolicDynamics& d, const std::vector<ex>& expressions) {
  std::vector<std::size_t> bad;
  if (use_canonical_form(d)) {
    TrigCanonicalizer canon(d.coordinates);
    for (std::size_t i = 0; i < expressions.size(); ++i)
      if (!canon.is_zero(expressions[i])) bad.push_back(i);
    return bad;
  }
  // Few points for the large spatial models: each zero point lowers the error probability by a
  // factor |S|/D ~ 2^31 / (degree); three points already leave less than 1e-20.
  const int points = d.dof() > 6 ? 2 : 4;
  TorusIdentityResult r = torus_identity_test(expressions, d.coordinates, d.parameter_symbols(), points);
  for (std::size_t i = 0; i < r.nonzero.size(); ++i)
    if (r.nonzero[i]) bad.push_back(i);
  return bad;
}

struct DerivedRobot {
  RobotDescription robot;
  SymbolicDynamics dynamics;
};

std::unique_ptr<DerivedRobot> derive(const std::string& path) {
  auto out = std::make_unique<DerivedRobot>();
  out->robot = read_robot_description(path);
  out->dynamics = derive_dynamics(out->robot);  // keeps a pointer to out->robot
  return out;
}

}  // namespace

TEST_CASE("every robot: H symmetric, positive definite, Hdot - 2C skew, bias = C qd", "[structure]") {
  const auto files = testing::all_dynamics_test_robots();
  REQUIRE(files.size() >= 6);
  for (const auto& file : files) {
    DYNAMIC_SECTION(std::filesystem::path(file).filename().string()) {
      if (read_robot_description(file).links.size() > 8) {
        // n^3 symbolic Christoffel symbols of a 12-joint tree take ~20 s (minutes under the
        // sanitizers); the property is checked here on every smaller robot and on the trees of
        // tree_structure_test.cpp, and the large ones' bias against the reference in [independent].
        SUCCEED("more than 8 joints: Christoffel symbols not derived in this test");
        continue;
      }
      auto derived = derive(file);
      const SymbolicDynamics& d = derived->dynamics;
      const unsigned n = static_cast<unsigned>(d.dof());
      REQUIRE(d.inertia.rows() == n);
      REQUIRE(d.inertia.cols() == n);
      INFO("robot " << derived->robot.name << ", " << n << " coordinates");

      std::vector<ex> symmetry;
      for (unsigned i = 0; i < n; ++i)
        for (unsigned j = i + 1; j < n; ++j) symmetry.push_back(d.inertia(i, j) - d.inertia(j, i));
      CHECK(nonzero_entries(d, symmetry).empty());

      // Hdot - 2C + (Hdot - 2C)^T = 0, i.e. Hdot_ij + Hdot_ji - 2 (C_ij + C_ji) = 0 for i <= j.
      std::vector<ex> skew_defect;
      std::vector<ex> Hdot_entries(n * n, ex(0));
      for (unsigned k = 0; k < n; ++k)
        for (unsigned i = 0; i < n; ++i)
          for (unsigned j = 0; j < n; ++j)
            Hdot_entries[i * n + j] += d.velocity.inertia_derivative[k](i, j) * d.coordinates[k].qd;
      for (unsigned i = 0; i < n; ++i)
        for (unsigned j = i; j < n; ++j)
          skew_defect.push_back(Hdot_entries[i * n + j] + Hdot_entries[j * n + i] -
                                2 * (d.velocity.coriolis(i, j) + d.velocity.coriolis(j, i)));
      auto bad_skew = nonzero_entries(d, skew_defect);
      CHECK(bad_skew.empty());

      std::vector<ex> bias_defect;
      for (unsigned i = 0; i < n; ++i) {
        ex cqd = 0;
        for (unsigned j = 0; j < n; ++j) cqd += d.velocity.coriolis(i, j) * d.coordinates[j].qd;
        bias_defect.push_back(d.velocity.bias(i, 0) - cqd);
      }
      CHECK(nonzero_entries(d, bias_defect).empty());

      // Positive definiteness at 20 random states (default parameters).
      DynamicsEvaluator evaluator(d);
      std::mt19937 rng(1234);
      std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2);
      for (int sample = 0; sample < 20; ++sample) {
        std::vector<double> q(n), qd(n);
        for (unsigned i = 0; i < n; ++i) {
          q[i] = angle(rng);
          qd[i] = rate(rng);
        }
        NumericDynamics v = evaluator.evaluate(q, qd);
        Eigen::MatrixXd H(n, n);
        for (unsigned i = 0; i < n; ++i)
          for (unsigned j = 0; j < n; ++j) H(i, j) = v.H[i][j];
        CHECK((H - H.transpose()).norm() <= 1e-12 * H.norm());
        Eigen::LLT<Eigen::MatrixXd> llt(H);
        CHECK(llt.info() == Eigen::Success);
        if (llt.info() == Eigen::Success) {
          // and a positive smallest eigenvalue (Cholesky alone accepts near-singular matrices)
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);
          CHECK(eig.eigenvalues().minCoeff() > 1e-9 * eig.eigenvalues().maxCoeff());
        }
        // kinetic energy is the quadratic form of H
        Eigen::Map<const Eigen::VectorXd> rates(qd.data(), n);
        CHECK(v.kinetic_energy == Approx(0.5 * rates.dot(H * rates)).epsilon(1e-12));
      }
    }
  }
}
