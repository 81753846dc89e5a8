#include "generator/analysis/branches.hpp"

#include "generator/symbolic/expression_printer.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

std::string joined_names(const AnalysisModel& m, const std::vector<int>& idx) {
  std::string s;
  for (int k : idx) s += (s.empty() ? "" : ", ") + m.coordinates[k].name;
  return s;
}

// The link a coordinate belongs to: its joint, or (flexible joints) the motor theta_m<k+1> of link k.
int link_of(const RobotDescription& robot, const Coordinate& c) {
  if (c.is_base) return -1;
  for (std::size_t k = 0; k < robot.links.size(); ++k)
    if (robot.links[k].joint_name == c.name) return static_cast<int>(k);
  const std::string motor = "theta_m";
  if (c.name.compare(0, motor.size(), motor) == 0) {
    const std::string digits = c.name.substr(motor.size());
    if (!digits.empty() && std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isdigit(ch) != 0; })) {
      const int k = std::stoi(digits) - 1;
      if (k >= 0 && k < static_cast<int>(robot.links.size())) return k;
    }
  }
  return -1;
}

int root_of(const RobotDescription& robot, int link) {
  while (robot.parent(link) != -1) link = robot.parent(link);
  return link;
}

// Exact rational points of the torus: t_k = tan(q_k / 2) rational, (c, s) = ((1 - t^2), 2 t) / (1 + t^2).
exmap torus_point(const std::vector<Coordinate>& coordinates, int point) {
  exmap at;
  for (std::size_t k = 0; k < coordinates.size(); ++k) {
    const int ki = static_cast<int>(k);
    const numeric t(2 * ki + 3 * point + 1, 4 * ki + point + 7);
    if (coordinates[k].trigonometric()) {
      at[coordinates[k].c] = (1 - t * t) / (1 + t * t);
      at[coordinates[k].s] = 2 * t / (1 + t * t);
    } else {
      at[coordinates[k].q] = t;
    }
  }
  return at;
}

// One design symbol free, the others at their values: the point conditions are univariate, and
// their gcd holds every common root (a constant gcd: no value of this symbol alone works).
std::string one_symbol_alone(const AnalysisModel& m, const ExactZeroTester& tester, const symbol& x,
                             const std::vector<ex>& polynomials, int failed, const std::vector<int>& working) {
  exmap others = m.values;
  others.erase(x);
  ex g = 0;
  for (const auto& p : polynomials) g = gcd(g, p.subs(others).expand());
  if (g.is_zero()) return "not computed: every point condition vanishes";
  if (is_a<numeric>(g)) return "never";
  std::string out;
  ex gf = factor(g);
  ex factors = is_a<mul>(gf) ? gf : ex(lst{gf});
  for (std::size_t k = 0; k < factors.nops(); ++k) {
    ex f = factors.op(k);
    if (is_a<power>(f)) f = f.op(0);
    if (is_a<numeric>(f) || f.degree(x) != 1) {
      if (!is_a<numeric>(f)) out += (out.empty() ? "" : "; ") + std::string("candidate root of ") + to_text(f) + " (not checked)";
      continue;
    }
    const ex value = (-f.coeff(x, 0) / f.coeff(x, 1)).normal();
    exmap at = others;
    at[x] = value;
    std::vector<ex> entries;
    for (int j : working) entries.push_back(m.inertia_symbolic(failed, j).subs(at));
    const bool works = tester.decide_all(entries).identically_zero;
    out += (out.empty() ? "" : "; ") + x.get_name() + " = " + to_text(value) + (works ? " (checked: h_ij = 0 identically)" : " (h_ij(q) still nonzero there)");
  }
  return out.empty() ? "never" : out;
}

// Design values under which every h_ij (j in `working`) vanishes identically: necessary at K
// exact torus points (a polynomial system in the design symbols alone), then checked on h_ij(q).
ParameterConditions vanishing_conditions(const AnalysisModel& m, const ExactZeroTester& tester, int failed,
                                         const std::vector<int>& working, std::string& method,
                                         std::vector<std::pair<std::string, std::string>>& per_symbol) {
  if (m.parameters.empty())
    return conditions_not_computed(ParameterConditions::Status::no_symbols, "no design symbols declared");
  if (m.parameters.size() > kMaxConditionSymbols)
    return conditions_not_computed(ParameterConditions::Status::not_computed,
                                   "not computed: more design symbols than the branch search handles");
  const int points = static_cast<int>(m.parameters.size()) + 2;
  std::vector<ex> polynomials;
  for (int p = 0; p < points; ++p) {
    const exmap at = torus_point(m.coordinates, p);
    for (int j : working) {
      const ex nd = m.inertia_symbolic(failed, j).subs(at).normal().numer_denom();
      if (!nd.op(0).is_zero()) polynomials.push_back(nd.op(0).expand());
    }
  }
  method = "necessary: h_ij = 0 at " + std::to_string(points) +
           " exact rational torus points (polynomials in the design symbols); sufficient: exact torus test of h_ij(q)";
  for (const auto& x : m.parameters)
    per_symbol.emplace_back(x.get_name(), one_symbol_alone(m, tester, x, polynomials, failed, working));
  ParameterConditions c = solve_polynomial_system(polynomials, m.parameters, *m.robot);
  for (const auto& sol : c.solutions)
    if (!sol.unsolved.empty())
      return conditions_not_computed(ParameterConditions::Status::not_computed,
                                     "not solved jointly: the conditions at the exact points are " +
                                         std::to_string(polynomials.size()) +
                                         " polynomial equations that the branch search does not reduce");
  if (c.status != ParameterConditions::Status::solved) {
    if (c.status == ParameterConditions::Status::no_solution && c.status_text.empty())
      c.status_text = "no design values: the conditions at the exact points have no solution";
    return c;
  }
  std::vector<ParameterSolution> kept;
  for (const auto& s : c.solutions) {
    exmap assign;
    for (const auto& [sym, value] : s.assignments) assign[sym] = value;
    std::vector<ex> entries;
    try {
      for (int j : working) entries.push_back(m.inertia_symbolic(failed, j).subs(assign).subs(m.values));
    } catch (const std::exception&) {
      continue;  // h_ij is not defined there (a vanishing denominator): not a solution
    }
    if (tester.decide_all(entries).identically_zero) kept.push_back(s);
  }
  if (kept.empty()) {
    std::string tried;
    for (const auto& s : c.solutions) tried += (tried.empty() ? "" : "; ") + s.text();
    c.status = ParameterConditions::Status::no_solution;
    c.status_text = "no design values: the conditions at the exact points hold only at " + tried +
                    ", where h_ij(q) is still not identically 0";
    c.solutions.clear();
  } else {
    c.solutions = kept;
  }
  return c;
}

}  // namespace

std::string BranchStructure::branch_name(int coordinate) const {
  const int b = branch_of.at(coordinate);
  return b < 0 ? std::string() : branches[b].name;
}

BranchStructure branch_structure(const AnalysisModel& model) {
  const RobotDescription& robot = *model.robot;
  BranchStructure out;
  out.fixed_base = robot.base.mode == BaseMode::fixed;
  std::vector<int> branch_of_link(robot.links.size(), -1);
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    const int root = root_of(robot, static_cast<int>(k));
    if (root == static_cast<int>(k)) {
      Branch b;
      b.root_link = robot.links[k].name;
      b.name = b.root_link;
      out.branches.push_back(b);
    }
    branch_of_link[k] = branch_of_link[root] >= 0 ? branch_of_link[root] : static_cast<int>(out.branches.size()) - 1;
  }
  // Named after the end effector of its leaf when it carries exactly one.
  for (std::size_t b = 0; b < out.branches.size(); ++b) {
    std::vector<std::string> ees;
    for (const auto& e : robot.end_effectors)
      if (branch_of_link[e.link] == static_cast<int>(b)) ees.push_back(e.name);
    if (ees.size() == 1) out.branches[b].name = ees.front();
  }
  for (const auto& c : model.coordinates) {
    const int link = link_of(robot, c);
    const int b = link < 0 ? -1 : branch_of_link[link];
    out.branch_of.push_back(b);
    if (b >= 0) out.branches[b].coordinates.push_back(static_cast<int>(out.branch_of.size()) - 1);
  }
  if (!out.several()) return out;
  std::string list;
  for (const auto& b : out.branches)
    list += std::string(list.empty() ? "" : "; ") + b.name + " (from " + b.root_link + "): " + joined_names(model, b.coordinates);
  out.statement = "branches: " + list;
  if (!out.fixed_base)
    out.notes.push_back(
        std::string("the branches share no moving body, so the joint block of the full H is zero between them; the ") +
        to_string(robot.base.mode) +
        " base couples them through its reaction (eliminated by momentum conservation, eqs. A2-A4: h_ij = -H_i0 "
        "H_00^-1 H_0j across branches), which vanishes in the limit of an immovable base (H_00^-1 -> 0: "
        "base mass and inertia -> infinity)");
  return out;
}

std::vector<CrossBranchCoupling> cross_branch_couplings(const AnalysisModel& model, const ExactZeroTester& tester,
                                                         const BranchStructure& branches, int failed,
                                                         const std::vector<CouplingResult>& couplings) {
  std::vector<CrossBranchCoupling> out;
  if (!branches.several() || branches.branch_of[failed] < 0) return out;
  for (std::size_t b = 0; b < branches.branches.size(); ++b) {
    if (static_cast<int>(b) == branches.branch_of[failed]) continue;
    CrossBranchCoupling x;
    x.failed = failed;
    x.branch = static_cast<int>(b);
    for (const auto& c : couplings)
      if (c.failed == failed && branches.branch_of[c.working] == static_cast<int>(b))
        (c.coupled ? x.coupled : x.decoupled).push_back(c.working);
    if (x.coupled.empty()) {
      x.conditions = conditions_not_computed(ParameterConditions::Status::holds_always,
                                             "h_ij = 0 identically with every joint of this branch");
    } else {
      x.conditions = vanishing_conditions(model, tester, failed, x.coupled, x.conditions_method, x.per_symbol);
    }
    out.push_back(x);
  }
  return out;
}

void confirm_branch_decoupling(BranchStructure& branches, const std::vector<CrossBranchCoupling>& all) {
  if (!branches.several() || !branches.fixed_base) return;
  std::size_t tested = 0;
  for (const auto& x : all) {
    if (!x.coupled.empty())
      throw std::logic_error("analysis: a fixed-base h_ij across branches is not identically zero");
    tested += x.decoupled.size();
  }
  branches.notes.push_back("fixed base: the branches are decoupled, h_ij = 0 identically for every pair of joints of "
                           "different branches (structural: no body is moved by joints of two branches, and each "
                           "body's Jacobian is zero in the columns of the joints that do not move it); confirmed by "
                           "the exact zero test of " + std::to_string(tested) + " failed/working cross-branch pairs");
}

}  // namespace recoverdyn::analysis
