// Helpers of the inputs tests: reading files, numeric H of a description, and an exact
// comparison of two symbolic inertia matrices derived from different descriptions (their
// GiNaC symbols are distinct objects: design symbols are matched by name, coordinates by index).
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace recoverdyn::inputs_testing {

inline std::string source_path(const std::string& relative) { return std::string(RECOVERDYN_SOURCE_DIR) + "/" + relative; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<double> random_angles(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  std::vector<double> q(n);
  for (auto& x : q) x = u(rng);
  return q;
}

// The substitution that renames `b`'s symbols into `a`'s (design symbols by name, coordinate
// symbols q, qd, c, s by position).
inline GiNaC::exmap rename_into(const SymbolicDynamics& a, const SymbolicDynamics& b) {
  GiNaC::exmap m;
  for (const auto& [name, sym] : b.robot->symbols) {
    auto it = a.robot->symbols.find(name);
    if (it != a.robot->symbols.end()) m[sym] = it->second;
  }
  for (std::size_t i = 0; i < b.coordinates.size() && i < a.coordinates.size(); ++i) {
    m[b.coordinates[i].q] = a.coordinates[i].q;
    m[b.coordinates[i].qd] = a.coordinates[i].qd;
    m[b.coordinates[i].c] = a.coordinates[i].c;
    m[b.coordinates[i].s] = a.coordinates[i].s;
  }
  return m;
}

// Number of entries of H that differ as exact canonical forms (0: identical H).
inline int differing_inertia_entries(const SymbolicDynamics& a, const SymbolicDynamics& b) {
  if (a.inertia.rows() != b.inertia.rows()) return -1;
  TrigCanonicalizer canon(a.coordinates);
  GiNaC::exmap rename = rename_into(a, b);
  int differing = 0;
  for (unsigned i = 0; i < a.inertia.rows(); ++i)
    for (unsigned j = 0; j < a.inertia.cols(); ++j)
      if (!canon.is_zero(a.inertia(i, j) - b.inertia(i, j).subs(rename))) ++differing;
  return differing;
}

inline double max_inertia_difference(const SymbolicDynamics& a, const SymbolicDynamics& b, const std::vector<double>& q) {
  std::vector<double> qd(q.size(), 0.0);
  NumericDynamics x = DynamicsEvaluator(a).evaluate(q, qd), y = DynamicsEvaluator(b).evaluate(q, qd);
  double worst = 0;
  for (std::size_t i = 0; i < x.H.size(); ++i)
    for (std::size_t j = 0; j < x.H.size(); ++j) worst = std::max(worst, std::abs(x.H[i][j] - y.H[i][j]));
  return worst;
}

}  // namespace recoverdyn::inputs_testing
