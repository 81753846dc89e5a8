#include "generator/analysis/analysis_model.hpp"

#include "generator/analysis/exact_zero.hpp"
#include "generator/analysis/parameter_conditions.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <stdexcept>

namespace recoverdyn::analysis {

using namespace GiNaC;

int AnalysisModel::index_of(const std::string& name) const {
  for (std::size_t k = 0; k < coordinates.size(); ++k)
    if (coordinates[k].name == name) return static_cast<int>(k);
  return -1;
}

std::vector<symbol> coordinate_inputs(const std::vector<Coordinate>& coordinates, const std::vector<symbol>& extra) {
  std::vector<symbol> inputs;
  for (const auto& c : coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    } else {
      inputs.push_back(c.q);
    }
    inputs.push_back(c.qd);
  }
  inputs.insert(inputs.end(), extra.begin(), extra.end());
  return inputs;
}

namespace {

// H' = T^T H T with v_t = v_G - B w / M: translation block M 1, coupling 0, rest H_rr - B^T B / M.
matrix rebase_translation_at_system_cm(const matrix& H, unsigned translations, const ex& total_mass) {
  const unsigned n = H.rows();
  matrix out(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned c = 0; c < n; ++c) {
      if (r < translations || c < translations) {
        out(r, c) = (r == c) ? total_mass : ex(0);
        continue;
      }
      ex correction = 0;
      for (unsigned k = 0; k < translations; ++k) correction += H(k, r) * H(k, c);
      out(r, c) = H(r, c) - correction / total_mass;
    }
  return out;
}

}  // namespace

AnalysisModel build_analysis_model(const RobotDescription& robot, std::size_t max_nodes) {
  AnalysisModel m;
  m.robot = &robot;
  // Only H enters the analysis: the Christoffel symbols (n^3 derivatives of H) are not derived.
  m.dynamics = derive_dynamics(robot, DerivationOptions{false});
  m.coordinates = m.dynamics.coordinates;
  m.parameters = m.dynamics.parameter_symbols();
  m.values = robot.default_substitution();
  m.inertia_symbolic = m.dynamics.inertia;
  if (robot.base.mode == BaseMode::floating) {
    const unsigned translations = robot.geometry == Geometry::planar ? 2 : 3;
    const ex total_mass = m.dynamics.kinematics.total_mass;
    // The translation block of H must be M 1 (base frame or world frame alike); check it exactly.
    TrigCanonicalizer canon(m.coordinates);
    for (unsigned r = 0; r < translations; ++r)
      for (unsigned c = 0; c < translations; ++c) {
        ex expected = r == c ? total_mass : ex(0);
        if (!canon.is_zero(m.inertia_symbolic(r, c) - expected))
          throw std::logic_error("analysis: the translation block of H is not M 1");
      }
    m.inertia_symbolic = rebase_translation_at_system_cm(m.inertia_symbolic, translations, total_mass);
    m.system_cm_translation = true;
    m.notes.push_back(
        "floating base: the translation coordinates are taken at the system CM (paper 1 Sec. II, ref. [11]); "
        "a thruster force on the base is the generalised force on the system-CM translation");
  }
  if (robot.base.mode == BaseMode::free_floating)
    m.notes.push_back("free-floating base: the spacecraft is eliminated by momentum conservation (paper 1 eqs. A2-A4); "
                      "H is the reduced inertia matrix of the joints");
  const unsigned n = m.inertia_symbolic.rows();
  m.inertia = matrix(n, n);
  for (unsigned r = 0; r < n; ++r)
    for (unsigned c = 0; c < n; ++c)
      m.inertia(r, c) = m.values.empty() ? m.inertia_symbolic(r, c) : m.inertia_symbolic(r, c).subs(m.values);
  // Only where the design conditions will be solved (parameter_conditions.hpp): few symbols, and
  // entries that run through few angles (expansion cost grows with the angles, not the DAG size).
  if (!m.parameters.empty() && m.parameters.size() <= kMaxConditionSymbols) {
    bool small = true;
    for (unsigned r = 0; r < n && small; ++r)
      for (unsigned c = r; c < n && small; ++c) {
        const ExpressionFacts f = expression_facts(m.inertia_symbolic(r, c), m.coordinates, m.parameters);
        small = f.nodes <= max_nodes && f.angles <= (f.rational ? kMaxAnglesRational : 4);
      }
    if (small) {
      TrigCanonicalizer canon(m.coordinates);
      m.symbolic_canonical.assign(n, std::vector<RationalEntry>(n));
      for (unsigned r = 0; r < n; ++r)
        for (unsigned c = r; c < n; ++c) {
          ex nd = m.inertia_symbolic(r, c).normal().numer_denom();
          RationalEntry e{canon.reduce_polynomial(nd.op(0)), canon.reduce_polynomial(nd.op(1))};
          m.symbolic_canonical[r][c] = e;
          m.symbolic_canonical[c][r] = e;
        }
    }
  }
  return m;
}

}  // namespace recoverdyn::analysis
