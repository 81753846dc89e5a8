// Substitution that visits every shared subexpression once. GiNaC's subs() rebuilds an
// expression as a tree: on the deep shared DAGs of a kinematic chain (the base-frame rotation of
// link k is a product of k joint rotations, 2^k terms as a tree) that is exponential in the
// chain's length. Here the rebuilt nodes are memoized by address, so the work is linear in the
// DAG size, and numbers fold as the substituted DAG is rebuilt bottom-up. Only symbols are
// replaced (no pattern matching, no algebraic substitution of products).
#pragma once

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace recoverdyn {

class DagSubstitution : public GiNaC::map_function {
 public:
  // symbols: symbol -> replacement; one memo serves every expression given to this object.
  explicit DagSubstitution(GiNaC::exmap symbols) : symbols_(std::move(symbols)) {}
  GiNaC::ex operator()(const GiNaC::ex& e) override;

 private:
  GiNaC::exmap symbols_;
  std::unordered_map<const GiNaC::basic*, GiNaC::ex> memo_;
  std::vector<GiNaC::ex> held_;  // keeps visited nodes alive: no address is reused
};

GiNaC::ex dag_subs(const GiNaC::ex& e, const GiNaC::exmap& symbols);

}  // namespace recoverdyn
