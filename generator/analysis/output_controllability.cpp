#include "generator/analysis/output_controllability.hpp"

#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <functional>
#include <random>
#include <stdexcept>

namespace recoverdyn::analysis {

using namespace GiNaC;

namespace {

// Exact rank of G at random rational torus points; each rank is a certified lower bound of the
// generic rank, and the maximum over k points is the generic rank up to a Schwartz-Zippel bound.
int generic_rank_at_torus_points(const AnalysisModel& model, const std::vector<int>& rows, const std::vector<int>& cols,
                                 bool through_inverse, int points, int& used_points) {
  const unsigned n = model.inertia.rows();
  std::vector<ex> entries;
  for (unsigned a = 0; a < n; ++a)
    for (unsigned b = 0; b < n; ++b) entries.push_back(model.inertia(a, b));
  ExpressionTape tape(coordinate_inputs(model.coordinates), entries);
  std::mt19937_64 rng(0x1991);
  std::uniform_int_distribution<long> num(-(1L << 20), 1L << 20), den(1, 1L << 20);
  int best = 0;
  used_points = 0;
  for (int attempt = 0; attempt < 4 * points && used_points < points; ++attempt) {
    std::vector<ex> in;
    for (const auto& c : model.coordinates) {
      numeric t = numeric(num(rng)) / numeric(den(rng));
      if (c.trigonometric()) {
        in.push_back((1 - t * t) / (1 + t * t));
        in.push_back(2 * t / (1 + t * t));
      } else {
        in.push_back(t);
      }
      in.push_back(0);
    }
    std::vector<ex> v;
    try {
      v = tape.evaluate_exact(in);
    } catch (const std::domain_error&) {
      continue;
    }
    matrix H(n, n);
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = 0; b < n; ++b) H(a, b) = v[a * n + b];
    matrix source = through_inverse ? H.inverse() : H;
    matrix G(rows.size(), cols.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (std::size_t c = 0; c < cols.size(); ++c) G(r, c) = source(rows[r], cols[c]);
    best = std::max(best, static_cast<int>(G.rank()));
    ++used_points;
    if (best == static_cast<int>(std::min(rows.size(), cols.size()))) break;  // certified maximal
  }
  return best;
}

}  // namespace

OutputControllability analyze_output_controllability(const AnalysisModel& model, const ExactZeroTester& tester,
                                                     const std::vector<int>& failed, const std::vector<int>& working,
                                                     const std::vector<int>& passive,
                                                     const std::vector<CouplingResult>& couplings) {
  OutputControllability oc;
  const int k = static_cast<int>(failed.size());
  oc.failed_count = k;
  oc.rank_full = 2 * k;
  if (working.empty()) {
    oc.matrix = "none (no working coordinate)";
    oc.method = "structural";
    oc.rank_generic = 0;
    return oc;
  }
  if (passive.empty() && k == 1) {
    // rank F_i = 2 where some h_ij != 0, 0 where all vanish (eq. 7).
    oc.matrix = "row " + model.coordinates[failed[0]].name + " of H, working columns (eq. 6-7)";
    bool any = false, all_canonical = true, some_never = false, all_computed = true;
    for (const auto& c : couplings) {
      all_canonical = all_canonical && c.method == "canonical form";
      if (!c.coupled) continue;
      any = true;
      if (c.vanishes.kind == ZeroSet::Kind::never) some_never = true;
      if (c.vanishes.kind == ZeroSet::Kind::not_computed) all_computed = false;
    }
    oc.method = all_canonical ? "canonical form" : couplings.empty() ? "structural" : couplings.front().method;
    for (const auto& c : couplings)
      if (c.method != "canonical form") oc.method = c.method;
    oc.rank_generic = any ? 2 : 0;
    if (!any || some_never) return oc;
    oc.drops_somewhere = true;
    if (!all_computed) {
      oc.drops_where.push_back("not computed: expression too large (where every coupling h_ij vanishes at once)");
      oc.drops_where_latex = oc.drops_where;
      return oc;
    }
    for (const auto& c : couplings) {
      if (!c.coupled) continue;
      std::string h = "h_" + model.coordinates[c.failed].name + model.coordinates[c.working].name;
      std::string hl = "h_{" + model.coordinates[c.failed].name + model.coordinates[c.working].name + "}";
      oc.drops_where.push_back(h + " = 0: " + c.vanishes.summary());
      std::string l = c.vanishes.kind == ZeroSet::Kind::angles ? c.vanishes.exact_form_latex : c.vanishes.equation_latex;
      oc.drops_where_latex.push_back(hl + " = 0:\\; " + l);
    }
    return oc;
  }
  const bool through_inverse = !passive.empty();
  std::vector<int> rows = failed;
  oc.matrix = through_inverse ? "rows of H^-1 of the failed coordinates, working columns (generalised eq. 6)"
                              : "coupling block H_FW (rank H_FW = rank of (H^-1)_FW, generalised eq. 6)";
  int used = 0;
  int r = generic_rank_at_torus_points(model, rows, working, through_inverse, 8, used);
  oc.rank_generic = 2 * r;
  oc.method = "exact torus evaluation, " + std::to_string(used) + (used == 1 ? " point" : " points");
  if (r < k) return oc;
  // Where the rank drops: the common zeros of the k x k minors of H_FW.
  if (through_inverse) {
    oc.drops_where.push_back("not computed (unactuated coordinates present)");
    oc.drops_where_latex = oc.drops_where;
    return oc;
  }
  TrigCanonicalizer canon(model.coordinates);
  std::vector<int> pick(k);
  std::vector<ex> minors;
  bool too_large = false;
  std::function<void(int, int)> choose = [&](int start, int depth) {
    if (too_large) return;
    if (depth == k) {
      matrix m(k, k);
      for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) m(a, b) = model.inertia(failed[a], working[pick[b]]);
      ex det = m.determinant(determinant_algo::laplace);
      if (!tester.small_enough(det)) {
        too_large = true;
        return;
      }
      ex num = canon.canonical_numerator(det);
      if (!num.is_zero()) minors.push_back(num);
      return;
    }
    for (int j = start; j < static_cast<int>(working.size()); ++j) {
      pick[depth] = j;
      choose(j + 1, depth + 1);
    }
  };
  choose(0, 0);
  if (too_large) {
    oc.drops_somewhere = true;
    oc.drops_where.push_back("not computed: expression too large");
    oc.drops_where_latex = oc.drops_where;
    return oc;
  }
  ex g = minors.empty() ? ex(0) : minors.front();
  for (std::size_t m = 1; m < minors.size(); ++m) g = gcd(g, minors[m]);
  bool constant = true;
  for (const auto& c : model.coordinates)
    if (g.has(c.c) || g.has(c.s) || g.has(c.q)) constant = false;
  if (!constant) {
    oc.drops_somewhere = true;
    ex shown = canon.to_trig_functions(sign_normalized(factor_expanded(g)));  // gcd()'s sign is GiNaC's choice
    oc.drops_where.push_back("every " + std::to_string(k) + "x" + std::to_string(k) + " minor of H_FW vanishes where " +
                             to_text(shown) + " = 0");
    oc.drops_where_latex.push_back(to_latex(shown) + " = 0");
  } else if (minors.size() > 1) {
    oc.drops_where.push_back("only where all " + std::to_string(minors.size()) + " nonzero " + std::to_string(k) + "x" +
                             std::to_string(k) + " minors of H_FW vanish at once (no common factor)");
    oc.drops_where_latex = oc.drops_where;
    oc.drops_somewhere = true;
  }
  return oc;
}

}  // namespace recoverdyn::analysis
