// Differentiation that visits every shared subexpression once. GiNaC's own diff() (and has(),
// and structural comparison of equal subtrees) walks an expression as a tree, which is
// exponential on the deep shared DAGs that kinematic chains and free-floating reductions
// produce; the memos here are keyed by node address.
#pragma once

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace recoverdyn {

class DagDifferentiator {
 public:
  explicit DagDifferentiator(GiNaC::symbol variable) : x_(std::move(variable)) {}
  GiNaC::ex operator()(const GiNaC::ex& e);

 private:
  bool depends(const GiNaC::ex& e);
  GiNaC::symbol x_;
  std::unordered_map<const GiNaC::basic*, GiNaC::ex> memo_;
  std::unordered_map<const GiNaC::basic*, bool> depends_;
  std::vector<GiNaC::ex> held_;  // keeps visited nodes alive: no address is reused
};

GiNaC::ex dag_diff(const GiNaC::ex& e, const GiNaC::symbol& x);

}  // namespace recoverdyn
