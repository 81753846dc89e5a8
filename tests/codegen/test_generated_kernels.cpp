// The committed generated kernels (generated/, linked into recoverdyn_runtime) against the
// symbolic model they were emitted from: every kernel of every robot in robots/ agrees with
// DynamicsEvaluator (straight from the symbolic expressions) at random states, to ~1e-12
// relative, plus structural facts (C qd = b, forward(inverse(qdd)) = qdd).
#include "generator/description/description_reader.hpp"
#include "generated/registry.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "runtime/model/kernel_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace recoverdyn;

namespace {

struct RobotCase {
  std::string file;
  RobotDescription robot;
};

std::vector<RobotCase> all_robots() {
  std::vector<RobotCase> out;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(RECOVERDYN_SOURCE_DIR) + "/robots"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) out.push_back({f, read_robot_description(f)});
  return out;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// |a - b|_inf <= tol * max(1, |b|_inf)
void check_close(const std::vector<double>& a, const std::vector<double>& b, double tol, const std::string& what) {
  REQUIRE(a.size() == b.size());
  double scale = std::max(1.0, max_abs(b)), err = 0;
  for (std::size_t i = 0; i < a.size(); ++i) err = std::max(err, std::fabs(a[i] - b[i]));
  INFO(what << ": error " << err << " scale " << scale);
  CHECK(err <= tol * scale);
}

std::vector<double> flatten(const std::vector<std::vector<double>>& m) {
  std::vector<double> out;
  for (const auto& row : m) out.insert(out.end(), row.begin(), row.end());
  return out;
}

}  // namespace

TEST_CASE("every robot in robots/ has generated kernels registered with the runtime", "[codegen]") {
  for (const auto& rc : all_robots()) {
    INFO(rc.file);
    CHECK(generated::builtin_registry().find(rc.robot.name) != nullptr);
  }
}

TEST_CASE("generated kernels agree with the symbolic model at random states", "[codegen]") {
  const double tol = 1e-12;
  std::mt19937_64 rng(20260101);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-1.5, 1.5);
  for (const auto& rc : all_robots()) {
    const runtime::KernelTable* k = generated::builtin_registry().find(rc.robot.name);
    REQUIRE(k != nullptr);
    // Over 8 joints (the 12-joint dual arm) the reference bias comes from H's tape derivatives
    // instead of n^3 symbolic Christoffel symbols (seconds, minutes under the sanitizers).
    SymbolicDynamics d = derive_dynamics(rc.robot, DerivationOptions{rc.robot.links.size() <= 8});
    DynamicsEvaluator evaluator(d);
    const int n = k->dof;
    REQUIRE(static_cast<std::size_t>(n) == d.dof());
    for (int i = 0; i < n; ++i) CHECK(d.coordinates[i].name == k->coordinate_names[i]);
    // The symbolic Coriolis matrix, for robots small enough to tape it.
    std::unique_ptr<ExpressionTape> coriolis_tape;
    std::vector<GiNaC::symbol> inputs;
    if (n <= 4) {
      for (const auto& c : d.coordinates) {
        if (c.trigonometric()) {
          inputs.push_back(c.c);
          inputs.push_back(c.s);
        }
        inputs.push_back(c.q);
        inputs.push_back(c.qd);
      }
      for (const auto& s : d.parameter_symbols()) inputs.push_back(s);
      std::vector<GiNaC::ex> entries;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) entries.push_back(d.velocity.coriolis(i, j));
      coriolis_tape = std::make_unique<ExpressionTape>(inputs, entries);
    }
    for (int sample = 0; sample < 4; ++sample) {
      INFO(rc.robot.name << " sample " << sample);
      std::vector<double> q(n), qd(n), qdd(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
        qdd[i] = rate(rng);
      }
      NumericDynamics ref = evaluator.evaluate(q, qd);
      std::vector<double> H(n * n), b(n), C(n * n), x(3), J(3 * n);
      k->mass_matrix(q.data(), H.data(), nullptr);
      check_close(H, flatten(ref.H), tol, "H");
      k->bias(q.data(), qd.data(), b.data(), nullptr);
      check_close(b, ref.bias, tol, "bias");
      CHECK(std::fabs(k->kinetic_energy(q.data(), qd.data(), nullptr) - ref.kinetic_energy) <=
            tol * std::max(1.0, std::fabs(ref.kinetic_energy)));
      k->end_effector(q.data(), x.data(), nullptr);
      check_close(x, ref.end_effector, tol, "end effector");

      // C qd = b (the Coriolis matrix is the Christoffel one, so it reproduces the bias).
      k->coriolis_matrix(q.data(), qd.data(), C.data(), nullptr);
      std::vector<double> Cqd(n, 0.0);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Cqd[i] += C[i * n + j] * qd[j];
      check_close(Cqd, ref.bias, 1e-11, "C qd");
      if (coriolis_tape) {
        std::vector<double> in;
        for (int i = 0; i < n; ++i) {
          if (d.coordinates[i].trigonometric()) {
            in.push_back(std::cos(q[i]));
            in.push_back(std::sin(q[i]));
          }
          in.push_back(q[i]);
          in.push_back(qd[i]);
        }
        for (const auto& name : rc.robot.symbol_order)
          in.push_back(GiNaC::ex_to<GiNaC::numeric>(rc.robot.symbol_defaults.at(name).evalf()).to_double());
        check_close(C, coriolis_tape->evaluate(in), tol, "Coriolis matrix vs symbolic");
      }

      std::vector<double> g(n, 0.0);
      if (ref.gravity && k->gravity) {
        k->gravity(q.data(), g.data(), nullptr);
        check_close(g, *ref.gravity, tol, "gravity");
      }
      if (ref.base_angular_velocity) {
        REQUIRE(k->base_velocity != nullptr);
        std::vector<double> w(ref.base_angular_velocity->size()), v(ref.base_linear_velocity->size());
        k->base_velocity(q.data(), qd.data(), w.data(), v.data(), nullptr);
        check_close(w, *ref.base_angular_velocity, tol, "base angular velocity");
        check_close(v, *ref.base_linear_velocity, tol, "base linear velocity");
      }

      // forward(inverse(qdd)) = qdd
      std::vector<double> tau(n), back(n);
      k->inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), nullptr);
      REQUIRE(k->forward_dynamics(q.data(), qd.data(), tau.data(), back.data(), nullptr) == runtime::KernelStatus::ok);
      check_close(back, qdd, 1e-9, "forward(inverse(qdd))");
      // inverse dynamics = H qdd + b + forces
      std::vector<double> expected(n);
      for (int i = 0; i < n; ++i) {
        expected[i] = ref.bias[i] + (ref.gravity ? (*ref.gravity)[i] : 0.0) +
                      (ref.spring_force ? (*ref.spring_force)[i] + (*ref.damping_force)[i] : 0.0);
        for (int j = 0; j < n; ++j) expected[i] += ref.H[i][j] * qdd[j];
      }
      check_close(tau, expected, tol, "inverse dynamics");

      // End-effector Jacobian: central difference of the position along a random direction.
      k->end_effector_jacobian(q.data(), J.data(), nullptr);
      std::vector<double> qp = q, qm = q, xp(3), xm(3), Jv(3, 0.0), fd(3);
      const double h = 1e-6;
      for (int i = 0; i < n; ++i) {
        qp[i] += h * qd[i];
        qm[i] -= h * qd[i];
      }
      k->end_effector(qp.data(), xp.data(), nullptr);
      k->end_effector(qm.data(), xm.data(), nullptr);
      for (int r = 0; r < 3; ++r) {
        fd[r] = (xp[r] - xm[r]) / (2 * h);
        for (int j = 0; j < n; ++j) Jv[r] += J[r * n + j] * qd[j];
      }
      check_close(Jv, fd, 1e-7, "end-effector Jacobian");
    }
  }
}
