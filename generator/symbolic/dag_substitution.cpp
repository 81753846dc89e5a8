#include "generator/symbolic/dag_substitution.hpp"

namespace recoverdyn {

using namespace GiNaC;

ex DagSubstitution::operator()(const ex& e) {
  if (is_a<symbol>(e)) {
    auto it = symbols_.find(e);
    return it == symbols_.end() ? e : it->second;
  }
  if (e.nops() == 0) return e;  // numbers, constants
  const basic* node = &ex_to<basic>(e);
  if (auto it = memo_.find(node); it != memo_.end()) return it->second;
  // map() hands every operand to this object and rebuilds the node (sums and products through
  // their evaluating constructors, so 0 * x and 1 * x fold away as in subs()).
  ex result = e.map(*this);
  held_.push_back(e);
  memo_.emplace(node, result);
  return result;
}

ex dag_subs(const ex& e, const exmap& symbols) {
  DagSubstitution s(symbols);
  return s(e);
}

}  // namespace recoverdyn
