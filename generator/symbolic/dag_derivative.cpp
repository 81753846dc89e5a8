#include "generator/symbolic/dag_derivative.hpp"

#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

bool DagDifferentiator::depends(const ex& e) {
  if (is_a<symbol>(e)) return e.is_equal(x_);
  if (is_a<numeric>(e)) return false;
  const basic* node = &ex_to<basic>(e);
  if (auto it = depends_.find(node); it != depends_.end()) return it->second;
  bool any = false;
  for (std::size_t i = 0; i < e.nops() && !any; ++i) any = depends(e.op(i));
  held_.push_back(e);
  depends_.emplace(node, any);
  return any;
}

ex DagDifferentiator::operator()(const ex& e) {
  if (is_a<symbol>(e)) return e.is_equal(x_) ? ex(1) : ex(0);
  if (!depends(e)) return 0;
  const basic* node = &ex_to<basic>(e);
  if (auto it = memo_.find(node); it != memo_.end()) return it->second;
  ex d;
  if (is_a<add>(e)) {
    exvector terms;
    terms.reserve(e.nops());
    for (std::size_t i = 0; i < e.nops(); ++i) {
      ex t = (*this)(e.op(i));
      if (!t.is_zero()) terms.push_back(t);
    }
    d = add(terms);
  } else if (is_a<mul>(e)) {
    exvector terms;
    for (std::size_t i = 0; i < e.nops(); ++i) {
      ex di = (*this)(e.op(i));
      if (di.is_zero()) continue;
      exvector factors;
      factors.reserve(e.nops());
      for (std::size_t j = 0; j < e.nops(); ++j) factors.push_back(j == i ? di : e.op(j));
      terms.push_back(mul(factors));
    }
    d = add(terms);
  } else if (is_a<power>(e)) {
    ex base = e.op(0), exponent = e.op(1);
    if (exponent.has(x_)) throw std::logic_error("dag_diff: variable in an exponent");
    d = exponent * pow(base, exponent - 1) * (*this)(base);
  } else {
    d = e.diff(x_);  // functions and anything else: GiNaC's rule (rare here)
  }
  held_.push_back(e);
  memo_.emplace(node, d);
  return d;
}

ex dag_diff(const ex& e, const symbol& x) {
  DagDifferentiator d(x);
  return d(e);
}

}  // namespace recoverdyn
