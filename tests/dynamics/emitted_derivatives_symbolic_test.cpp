// The derivative programs that the generator emits as inverse_dynamics_derivatives (forward
// differentiation of the recursions' bindings, generator/dynamics/binding_derivatives.hpp),
// expanded back into expressions and compared SYMBOLICALLY with the Lagrangian model of the
// paper 1 robots (every parameter a design symbol). Fig. 2, fixed base:
//   d tau_i/d q_k at qd = 0 has the qdd_j coefficient dh_ij/dq_k (eq. 1, H of eq. A1);
//   d tau_i/d qd_k = d b_i/d qd_k with b = C(q, qd) qd of eq. (1).
// Fig. 3, free-floating: the kernel differentiates the full system's Newton-Euler forces
// f = Hf (0, qdd) + c(V), V = (nu_b, qd), and eliminates the base numerically; so
//   d f_m/d q_k at V = 0 has the qdd_j coefficient d(Hf)_m,j/dq_k (Hf of eqs. A2-A4 before the
//   elimination), and the partials along V satisfy the power identity V . c = 1/2 V^T dHf/dt V
//   (the Euler-Poincare terms do no work) differentiated by V_b:
//   c_b + sum_m V_m dc_m/dV_b = (dHf/dt V)_b + [V_b = qd_j] 1/2 V^T dHf/dq_j V.
// Each difference must have the exact canonical form 0 (reduced modulo s^2 + c^2 - 1).
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/binding_derivatives.hpp"
#include "generator/dynamics/spatial_recursions.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace recoverdyn;
using namespace GiNaC;

namespace {

// The bindings substituted in order: every expression over the inputs alone.
exmap expand(const Bindings& bindings) {
  exmap values;
  for (const auto& [s, e] : bindings) values[s] = e.subs(values);
  return values;
}

void check_fixed(const std::string& file) {
  const RobotDescription robot = read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + file);
  const SymbolicDynamics d = derive_dynamics(robot);
  const TrigCanonicalizer canon(d.coordinates);
  const std::size_t n = d.coordinates.size();
  std::vector<ex> qd, qdd;
  std::vector<symbol> accelerations;
  for (std::size_t i = 0; i < n; ++i) {
    qd.push_back(d.coordinates[i].qd);
    accelerations.emplace_back("qdd" + std::to_string(i));
    qdd.push_back(accelerations.back());
  }
  SpatialRecursions rnea(d.kinematics);
  const std::vector<ex> tau = rnea.newton_euler(qd, qdd);
  const Bindings bindings = rnea.bindings();
  const StateDerivatives derivatives = differentiate_along_state(bindings, tau, d.coordinates);
  Bindings all = bindings;
  all.insert(all.end(), derivatives.bindings.begin(), derivatives.bindings.end());
  const exmap values = expand(all);
  exmap at_rest;
  for (const auto& c : d.coordinates) at_rest[c.qd] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    CoordinateDifferentiator along(d.coordinates[k]);
    for (std::size_t i = 0; i < n; ++i) {
      INFO(file << ": row " << i << ", variable " << k);
      const ex dq = derivatives.by_coordinate[k][i].subs(values).subs(at_rest);
      for (std::size_t j = 0; j < n; ++j)
        CHECK(canon.is_zero(dq.diff(accelerations[j]) - along(d.inertia(i, j))));
      const ex dqd = derivatives.by_rate[k][i].subs(values);
      CHECK(canon.is_zero(dqd - d.velocity.bias(i, 0).diff(ex_to<symbol>(d.coordinates[k].qd))));
    }
  }
}


void check_free_floating(const std::string& file) {
  const RobotDescription robot = read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + file);
  const SymbolicDynamics d = derive_dynamics(robot);
  const TrigCanonicalizer canon(d.coordinates);
  const matrix& Hf = d.full_blocks.full;
  const int n = static_cast<int>(d.coordinates.size()), full = static_cast<int>(Hf.rows()), nb = full - n;
  std::vector<ex> qd, qdd, twist, V;
  std::vector<symbol> accelerations;
  for (int r = 0; r < nb; ++r) {
    twist.push_back(symbol("nu_b" + std::to_string(r)));
    V.push_back(twist.back());
  }
  for (int i = 0; i < n; ++i) {
    qd.push_back(d.coordinates[i].qd);
    V.push_back(qd.back());
    accelerations.emplace_back("qdd" + std::to_string(i));
    qdd.push_back(accelerations.back());
  }
  SpatialRecursions rnea(d.kinematics, twist);
  const std::vector<ex> f = rnea.newton_euler(qd, qdd);
  const Bindings bindings = rnea.bindings();
  // Partials along q_k, qd_k (state) and nu_b, as the kernel takes them.
  const StateDerivatives state = differentiate_along_state(bindings, f, d.coordinates);
  Bindings all = bindings;
  all.insert(all.end(), state.bindings.begin(), state.bindings.end());
  std::vector<std::vector<ex>> by_velocity;  // [b]: d f / d V_b
  for (int b = 0; b < nb; ++b) {
    Coordinate along = rate_as_coordinate(d.coordinates[0]);
    along.q = ex_to<symbol>(twist[b]);
    DifferentiatedBindings db = differentiate_bindings(bindings, f, along, "dnu" + std::to_string(b));
    all.insert(all.end(), db.bindings.begin(), db.bindings.end());
    by_velocity.push_back(db.outputs);
  }
  for (int k = 0; k < n; ++k) by_velocity.push_back(state.by_rate[k]);
  const exmap values = expand(all);
  exmap at_rest, no_acceleration;
  for (const ex& v : V) at_rest[v] = 0;
  for (const ex& a : qdd) no_acceleration[a] = 0;
  std::vector<matrix> dHf;
  matrix Hf_dot(full, full);
  for (int k = 0; k < n; ++k) {
    CoordinateDifferentiator along(d.coordinates[k]);
    matrix D(full, full);
    for (int i = 0; i < full; ++i)
      for (int j = 0; j < full; ++j) D(i, j) = along(Hf(i, j));
    dHf.push_back(D);
    Hf_dot = Hf_dot.add(D.mul_scalar(qd[k]));
    for (int m = 0; m < full; ++m) {
      INFO(file << ": dHf row " << m << ", coordinate " << k);
      const ex dq = state.by_coordinate[k][m].subs(values).subs(at_rest);
      for (int j = 0; j < n; ++j) CHECK(canon.is_zero(dq.diff(accelerations[j]) - D(m, nb + j)));
    }
  }
  for (int b = 0; b < full; ++b) {
    INFO(file << ": power identity along velocity " << b);
    ex lhs = f[b].subs(values).subs(no_acceleration);
    for (int m = 0; m < full; ++m) lhs += V[m] * by_velocity[b][m].subs(values).subs(no_acceleration);
    ex rhs = 0;
    for (int m = 0; m < full; ++m) rhs += Hf_dot(b, m) * V[m];
    if (b >= nb)
      for (int i = 0; i < full; ++i)
        for (int m = 0; m < full; ++m) rhs += V[i] * dHf[b - nb](i, m) * V[m] / 2;
    CHECK(canon.is_zero(lhs - rhs));
  }
}

}  // namespace

TEST_CASE("emitted derivative programs equal the symbolic dH/dq and db/dqd on the paper 1 robots",
          "[derivatives][paper]") {
  check_fixed("pd1991_fixed_2link.yaml");
  check_free_floating("pd1991_free_floating.yaml");
}
