// Differentiation that visits every shared subexpression once. GiNaC's own diff() walks an
// expression as a tree, which is exponential on the deep shared DAGs that kinematic chains
// and free-floating reductions produce.
#pragma once

#include <ginac/ginac.h>

#include <unordered_map>

namespace recoverdyn {

class DagDifferentiator {
 public:
  explicit DagDifferentiator(GiNaC::symbol variable) : x_(std::move(variable)) {}
  GiNaC::ex operator()(const GiNaC::ex& e);

 private:
  GiNaC::symbol x_;
  std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
};

GiNaC::ex dag_diff(const GiNaC::ex& e, const GiNaC::symbol& x);

}  // namespace recoverdyn
