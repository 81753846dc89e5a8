#include "generator/analysis/parameter_conditions.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

bool is_coordinate_variable(const ex& e, const std::vector<Coordinate>& coordinates) {
  for (const auto& c : coordinates)
    if (e.is_equal(c.c) || e.is_equal(c.s) || e.is_equal(c.q) || e.is_equal(c.qd)) return true;
  return false;
}

// Splits a product term into (coordinate monomial, parameter coefficient).
std::pair<ex, ex> split_term(const ex& term, const std::vector<Coordinate>& coordinates) {
  ex monomial = 1, coefficient = 1;
  auto take = [&](const ex& factor) {
    ex base = is_a<power>(factor) ? factor.op(0) : factor;
    if (is_coordinate_variable(base, coordinates)) monomial *= factor;
    else coefficient *= factor;
  };
  if (is_a<mul>(term))
    for (const auto& f : term) take(f);
  else
    take(term);
  return {monomial, coefficient};
}

// A product of symbols and a number (nonzero whenever its symbols are).
bool is_monomial(const ex& e) {
  if (is_a<numeric>(e)) return !e.is_zero();
  if (is_a<symbol>(e)) return true;
  if (is_a<power>(e)) return is_a<symbol>(e.op(0));
  if (is_a<mul>(e)) {
    for (const auto& f : e)
      if (!is_monomial(f)) return false;
    return true;
  }
  return false;
}

// In canonical order and sign (leading term positive): factor() hands them over in GiNaC's
// address-dependent operand order, and the branch search must not depend on that.
std::vector<ex> irreducible_factors(const ex& p) {
  ex f = factor_expanded(p);
  std::vector<ex> out;
  auto add = [&](const ex& e) {
    ex base = is_a<power>(e) ? e.op(0) : e;
    if (is_a<numeric>(base)) return;
    base = sign_normalized(base);
    for (const auto& o : out)
      if (o.is_equal(base)) return;
    out.push_back(base);
  };
  if (is_a<mul>(f))
    for (const auto& e : f) add(e);
  else
    add(f);
  sort_canonically(out);
  return out;
}

std::size_t term_count(const ex& p) { return is_a<add>(p) ? p.nops() : 1; }

struct Branch {
  std::vector<std::pair<symbol, ex>> assignments;
  std::vector<ex> unsolved;
  bool rational_values = false;  // some value has a symbolic denominator: substitute with normal()
};

class Solver {
 public:
  Solver(const std::vector<symbol>& symbols) : symbols_(symbols) {}
  std::vector<Branch> run(const std::vector<ex>& polynomials) {
    solve(polynomials, Branch{}, 0);
    return out_;
  }

 private:
  void solve(std::vector<ex> polynomials, Branch branch, int depth) {
    exmap subs;
    for (const auto& [s, v] : branch.assignments) subs[s] = v;
    std::vector<ex> remaining;
    // Smallest first: an inconsistent branch usually shows in a small polynomial.
    std::stable_sort(polynomials.begin(), polynomials.end(),
                     [](const ex& a, const ex& b) { return term_count(a) < term_count(b); });
    for (const auto& p : polynomials) {
      ex q = subs.empty() ? p : p.subs(subs);
      q = branch.rational_values ? q.normal().numer().expand() : q.expand();
      work_ += term_count(q);
      if (q.is_zero()) continue;
      if (is_a<numeric>(q)) return;  // inconsistent branch
      bool known = false;
      for (const auto& u : branch.unsolved) {
        ex quotient;
        if (divide(q, u, quotient)) known = true;
      }
      if (!known) remaining.push_back(sign_normalized(q));  // normal() chose the numerator's sign
    }
    if (remaining.empty()) {
      out_.push_back(branch);
      return;
    }
    if (depth >= static_cast<int>(symbols_.size()) + 2 || ++visited_ > kMaxBranches || work_ > kMaxWork) {
      truncated_ = true;
      for (const auto& p : remaining) branch.unsolved.push_back(p);
      out_.push_back(branch);
      return;
    }
    auto simplest = std::min_element(remaining.begin(), remaining.end(),
                                     [](const ex& a, const ex& b) { return term_count(a) < term_count(b); });
    for (const ex& f : irreducible_factors(*simplest)) {
      Branch next = branch;
      bool solved = false;
      for (const auto& x : symbols_) {
        if (f.degree(x) != 1) continue;
        ex a = f.coeff(x, 1);
        if (!is_monomial(a)) continue;
        ex value = (-(f - a * x) / a).normal();
        if (!is_a<numeric>(a)) next.rational_values = true;
        for (auto& [s, v] : next.assignments) v = v.subs(x == value).normal();
        next.assignments.emplace_back(x, value);
        solved = true;
        break;
      }
      if (!solved) next.unsolved.push_back(f);
      solve(remaining, next, depth + 1);
    }
  }

  std::vector<symbol> symbols_;
  std::vector<Branch> out_;
  int visited_ = 0;
  long work_ = 0;  // polynomial terms produced so far: bounds the search on large systems
  static constexpr int kMaxBranches = 40;
  static constexpr long kMaxWork = 300000;

 public:
  bool truncated_ = false;
  int visited() const { return visited_; }
};

std::set<std::string> keys_of(const ParameterSolution& s) {
  std::set<std::string> k;
  for (const auto& [x, v] : s.assignments) k.insert(to_text(x) + "=" + to_text(v));
  for (const auto& u : s.unsolved) k.insert(to_text(sign_normalized(u)) + "=0");
  return k;
}

}  // namespace

std::vector<ex> coordinate_coefficients(const ex& reduced_polynomial, const std::vector<Coordinate>& coordinates) {
  ex p = reduced_polynomial.expand();
  std::vector<std::pair<ex, ex>> by_monomial;
  auto add_term = [&](const ex& term) {
    auto [monomial, coefficient] = split_term(term, coordinates);
    for (auto& [m, c] : by_monomial)
      if (m.is_equal(monomial)) {
        c += coefficient;
        return;
      }
    by_monomial.emplace_back(monomial, coefficient);
  };
  if (is_a<add>(p))
    for (const auto& t : p) add_term(t);
  else if (!p.is_zero())
    add_term(p);
  // In the order of the monomials' canonical text, not GiNaC's operand order.
  std::vector<std::pair<std::string, ex>> keyed;
  for (auto& [m, c] : by_monomial) {
    ex e = c.expand();
    if (!e.is_zero()) keyed.emplace_back(to_text(m), e);
  }
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return natural_less(a.first, b.first); });
  std::vector<ex> out;
  for (auto& [key, e] : keyed) out.push_back(e);
  return out;
}

std::string ParameterSolution::text() const {
  std::string out;
  for (const auto& [x, v] : assignments) out += (out.empty() ? "" : " and ") + to_text(x) + " = " + to_text(factor_expanded(v));
  for (const auto& u : unsolved) out += (out.empty() ? "" : " and ") + to_text(sign_normalized(factor_expanded(u))) + " = 0";
  return out;
}

std::string ParameterSolution::latex() const {
  std::string out;
  for (const auto& [x, v] : assignments)
    out += (out.empty() ? "" : " \\;\\wedge\\; ") + to_latex(x) + " = " + to_latex(factor_expanded(v));
  for (const auto& u : unsolved)
    out += (out.empty() ? "" : " \\;\\wedge\\; ") + to_latex(sign_normalized(factor_expanded(u))) + " = 0";
  return out;
}

ParameterConditions conditions_not_computed(ParameterConditions::Status status, std::string why) {
  ParameterConditions c;
  c.status = status;
  c.status_text = std::move(why);
  return c;
}

ParameterConditions solve_polynomial_system(const std::vector<ex>& polynomials, const std::vector<symbol>& symbols,
                                            const RobotDescription& robot, const std::vector<ex>& denominators,
                                            const std::vector<Coordinate>& coordinates) {
  ParameterConditions result;
  // The same polynomial (up to a constant factor) often appears for many monomials: keep one.
  std::vector<ex> system;
  for (const auto& p : polynomials) {
    ex e = p.expand();
    if (e.is_zero()) continue;
    ex primitive = (e / e.integer_content()).expand();
    bool seen = false;
    for (const auto& q : system) seen = seen || q.is_equal(primitive) || q.is_equal((-primitive).expand());
    if (!seen) system.push_back(primitive);
  }
  if (system.empty()) {
    result.status = ParameterConditions::Status::holds_always;
    result.status_text = "holds for every value of the design symbols";
    return result;
  }
  Solver solver(symbols);
  std::vector<Branch> branches = solver.run(system);
  auto roles = parameter_roles(robot);
  exmap defaults = robot.default_substitution();
  std::vector<ParameterSolution> solutions;
  TrigCanonicalizer canon(coordinates);
  for (const auto& b : branches) {
    exmap assigned;
    for (const auto& [x, v] : b.assignments) assigned[x] = v;
    bool singular = false;
    for (const auto& d : denominators)
      if (canon.reduce_polynomial(d.subs(assigned).normal().numer()).is_zero()) singular = true;
    if (singular) continue;
    ParameterSolution s;
    s.assignments = b.assignments;
    s.unsolved = b.unsolved;
    for (const auto& [x, v] : s.assignments) {
      auto it = roles.find(x.get_name());
      if (it == roles.end()) continue;
      const ParameterRole& role = it->second;
      if (v.is_zero()) {
        std::string r = reading_of_zero(role, robot);
        if (!r.empty()) s.readings.push_back(x.get_name() + " = 0: " + r);
        if (role.nonnegative()) s.degenerate = true;
      } else {
        // A mass or inertia - or, in the planar l/r convention of paper 1 Fig. 3, a distance -
        // that would have to be negative at the other parameters' values.
        const bool planar_distance = robot.geometry == Geometry::planar &&
                                     (role.kind == ParameterKind::cm_offset || role.kind == ParameterKind::joint_offset);
        ex at_defaults = v.subs(defaults).evalf();
        if ((role.nonnegative() || planar_distance) && is_a<numeric>(at_defaults) &&
            ex_to<numeric>(at_defaults).is_negative()) {
          s.degenerate = true;
          s.readings.push_back("unphysical: needs a negative " + role.what + " (" + x.get_name() + " < 0)");
        }
      }
    }
    solutions.push_back(std::move(s));
  }
  // Keep the largest solution sets: drop a solution whose conditions contain another's.
  std::vector<std::set<std::string>> keys;
  for (const auto& s : solutions) keys.push_back(keys_of(s));
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    bool redundant = false;
    for (std::size_t j = 0; j < solutions.size() && !redundant; ++j) {
      if (i == j) continue;
      bool subset = std::includes(keys[i].begin(), keys[i].end(), keys[j].begin(), keys[j].end());
      if (subset && (keys[i] != keys[j] || j < i)) redundant = true;
    }
    if (!redundant) result.solutions.push_back(solutions[i]);
  }
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const ParameterSolution& a, const ParameterSolution& b) {
                     if (a.degenerate != b.degenerate) return !a.degenerate;
                     return a.assignments.size() + a.unsolved.size() < b.assignments.size() + b.unsolved.size();
                   });
  result.status = result.solutions.empty() ? ParameterConditions::Status::no_solution
                                           : ParameterConditions::Status::solved;
  result.status_text = result.solutions.empty() ? "no values of the design symbols make it hold"
                                                : std::to_string(result.solutions.size()) + " solution family(ies)";
  if (solver.truncated_)
    result.status_text += " (branch search truncated after " + std::to_string(solver.visited() - 1) +
                          " branches: solutions listed with their unsolved remainder)";
  if (std::getenv("RECOVERDYN_ANALYSIS_TRACE"))
    std::fprintf(stderr, "[analysis]   solver: %zu polynomials, %d branches\n", system.size(), solver.visited());
  return result;
}

}  // namespace recoverdyn::analysis
