// Paper 1 failure recovery: for every (failed i, sacrificed j) pair whose coupling h_ij is not
// identically zero, the reduced dynamics H~, C~ of eqs. (9)-(11), the computed torque of eq.
// (12) and the PD law of eq. (23). The singular test of eqs. (9)-(12) is relative,
// |h_ij| < threshold sqrt(|h_ii h_jj|) (support/failure_recovery.inc), as in the runtime.
#include "generator/codegen/kernels/families.hpp"
#include "generator/codegen/numeric_blocks.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <fmt/format.h>

#include <memory>
#include <random>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

void recovery_kernels(KernelContext& c, const FailurePair& pair) {
  const int n = c.n, m = n - 1;
  std::string z_names, rows;
  for (int k = 0; k < n; ++k) {
    if (k != pair.sacrificed) z_names += (z_names.empty() ? "" : ", ") + c.d.coordinates[k].name;
    if (k != pair.failed) rows += (rows.empty() ? "" : ", ") + c.d.coordinates[k].name;
  }
  const OperationCount dynamics = c.find("dynamics").count;  // H and h = C qd + forces
  const std::string dynamics_call = "  double H[dof * dof];\n  double h[dof];\n  dynamics(q, qd, H, h, p);\n";
  KernelSpec reduced = c.pair_spec(
      "reduced_dynamics", pair,
      fmt::format("Reduced dynamics H~ zdd + C~ = tau~ (paper 1 eqs. 9-11) with joint {0} failed (tau = 0) and {1} "
                  "sacrificed: z = ({2}), tau~ = torques of ({3}); H~_rm = h_rm - h_r{1} h_{0}m / h_{0}{1}, "
                  "C~_r = h_r - h_r{1} h_{0} / h_{0}{1}, h = C qd + forces. Status::singular (zeros) when |h_{0}{1}| < "
                  "singular_threshold sqrt(|h_{0}{0} h_{1}{1}|).",
                  pair.failed_name, pair.sacrificed_name, z_names, rows));
  reduced.body = dynamics_call +
                 fmt::format("  return reduce_failed_joint({}, {}, H, h, singular_threshold, H_reduced, C_reduced);\n",
                             pair.failed, pair.sacrificed);
  reduced.count = dynamics;
  reduced.count.divisions += m;
  reduced.count.multiplications += m * m + m + 2;  // + the relative singular test
  reduced.count.function_calls += 1;
  reduced.count.additions += m * m + m;
  c.result.kernels.push_back(reduced);

  KernelSpec torque = c.pair_spec(
      "failure_recovery_torque", pair,
      fmt::format("Failure-recovery computed torque (paper 1 eq. 12) with joint {0} failed and {1} sacrificed: "
                  "tau~ = C~ + H~ (Kp (z_des - z) - Kd zdot), z = ({2}); tau[{3}] = 0. Applied to the robot it gives "
                  "zdd = Kp (z_des - z) - Kd zdot; q_{0} converges when the inertia does not depend on {0} (eq. 16). "
                  "Status::singular and tau = 0 when |h_{0}{1}| < singular_threshold sqrt(|h_{0}{0} h_{1}{1}|).",
                  pair.failed_name, pair.sacrificed_name, z_names, pair.failed));
  torque.body = dynamics_call +
                fmt::format("  return failure_recovery_law({}, {}, q, qd, H, h, z_des, kp, kd, singular_threshold, tau);\n",
                            pair.failed, pair.sacrificed);
  torque.count = dynamics + failure_recovery_law_count(n);
  c.result.kernels.push_back(torque);

  KernelSpec pd = c.pair_spec(
      "pd_failure_recovery_torque", pair,
      fmt::format("Simple PD law of paper 1 eq. (23): joint {1} acts on the failed joint {0} through the coupling "
                  "h_{0}{1}: tau_{1} = Kp ({0}_des - {0}) - Kd {0}_dot, every other torque 0.",
                  pair.failed_name, pair.sacrificed_name));
  pd.body = fmt::format("  for (int i = 0; i < dof; ++i) tau[i] = 0.0;\n"
                        "  tau[{}] = kp * (q_failed_des - q[{}]) - kd * qd[{}];\n",
                        pair.sacrificed, pair.failed, pair.failed);
  pd.count.multiplications = 2;
  pd.count.additions = 2;
  c.result.kernels.push_back(pd);
}

}  // namespace

void build_failure_recovery(KernelContext& c) {
  c.result.failure_pairs = coupled_pairs(c.d);
  if (c.result.failure_pairs.empty()) return;
  c.result.support_sources.push_back(failure_recovery_source());
  for (const FailurePair& pair : c.result.failure_pairs) recovery_kernels(c, pair);
}

std::vector<FailurePair> coupled_pairs(const SymbolicDynamics& d, int points) {
  const int n = static_cast<int>(d.dof());
  std::vector<symbol> inputs;
  for (const auto& c : d.coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);
  }
  std::vector<symbol> params = d.parameter_symbols();
  inputs.insert(inputs.end(), params.begin(), params.end());
  // H (free-floating: with the base) exactly at rational points; from the composite rigid body
  // algorithm where it applies (O(n^2) operations on the growing rationals instead of the
  // O(n^3) nodes of the base-frame expression).
  const matrix& H = d.free_floating ? d.full_blocks.full : d.inertia;
  std::unique_ptr<RecursiveInertia> recursive;
  std::unique_ptr<ExpressionTape> tape;
  if (recursions_apply(d)) {
    recursive = std::make_unique<RecursiveInertia>(d.kinematics, d.free_floating.has_value(), inputs);
  } else {
    std::vector<ex> entries;
    for (unsigned i = 0; i < H.rows(); ++i)
      for (unsigned j = 0; j < H.cols(); ++j) entries.push_back(H(i, j));
    tape = std::make_unique<ExpressionTape>(inputs, entries);
  }
  const int dim = static_cast<int>(H.rows()), nb = dim - n;
  if (recursive && recursive->dimension() != H.rows()) throw std::logic_error("coupled_pairs: inertia dimensions differ");

  std::mt19937_64 rng(0x5eed);
  std::uniform_int_distribution<long> numerator(-(1L << 31), 1L << 31), denominator(1, 1L << 31);
  auto random_rational = [&] { return numeric(numerator(rng)) / numeric(denominator(rng)); };
  std::vector<std::vector<bool>> nonzero(n, std::vector<bool>(n, false));
  for (int point = 0; point < points; ++point) {
    std::vector<ex> values;
    for (const auto& c : d.coordinates) {
      if (c.trigonometric()) {  // rational point of the circle
        numeric t = random_rational(), den = 1 + t * t;
        values.push_back((1 - t * t) / den);
        values.push_back(2 * t / den);
      }
      values.push_back(random_rational());
    }
    for (std::size_t k = 0; k < params.size(); ++k) values.push_back(abs(random_rational()) + 1);
    std::vector<ex> v = recursive ? recursive->exact(values) : tape->evaluate_exact(values);
    matrix M(dim, dim);
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j) M(i, j) = v[i * dim + j];
    matrix Hq(n, n);
    if (nb > 0) {  // exact Schur complement
      matrix Hbb(nb, nb), Hbq(nb, n);
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < nb; ++j) Hbb(i, j) = M(i, j);
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < n; ++j) Hbq(i, j) = M(i, nb + j);
      matrix X = Hbb.inverse().mul(Hbq);
      matrix S = Hbq.transpose().mul(X);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Hq(i, j) = M(nb + i, nb + j) - S(i, j);
    } else {
      Hq = M;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j && !Hq(i, j).normal().is_zero()) nonzero[i][j] = true;
  }
  std::vector<FailurePair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (nonzero[i][j]) pairs.push_back({i, j, d.coordinates[i].name, d.coordinates[j].name});
  return pairs;
}

}  // namespace recoverdyn::codegen
