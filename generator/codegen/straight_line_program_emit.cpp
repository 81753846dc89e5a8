// StraightLineProgram's statements in dependency order and their C++ text.
#include "generator/codegen/straight_line_program.hpp"

#include "generator/codegen/cpp_writer.hpp"
#include "generator/codegen/scoped_timer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace recoverdyn::codegen {

std::vector<int> StraightLineProgram::post_order(const std::vector<int>& roots) const {
  // Iterative depth-first search: kinematic DAGs can be thousands of levels deep.
  std::vector<int> order;
  std::vector<char> state(canonical_.size(), 0);  // 0 new, 1 open, 2 done
  for (int root : roots) {
    std::vector<std::pair<int, std::size_t>> stack{{root, 0}};
    while (!stack.empty()) {
      int id = stack.back().first;
      if (state[id] == 2) {
        stack.pop_back();
        continue;
      }
      state[id] = 1;
      const CanonicalNode& n = canonical_[id];
      std::size_t count = n.factors.size() + n.terms.size();
      std::size_t& next = stack.back().second;
      if (next < count) {
        int dep = next < n.factors.size() ? n.factors[next] : n.terms[next - n.factors.size()].first;
        ++next;
        if (state[dep] == 0) stack.emplace_back(dep, 0);
        continue;
      }
      state[id] = 2;
      order.push_back(id);
      stack.pop_back();
    }
  }
  return order;
}

std::string StraightLineProgram::canonical_text(const CanonicalRef& r) const {
  if (r.node < 0) {
    std::string lit = double_literal(std::fabs(r.literal));
    return r.literal < 0 ? "-" + lit : lit;
  }
  return (r.negated ? "-" : "") + canonical_[r.node].name;
}

std::string StraightLineProgram::canonical_expression(const CanonicalNode& n, OperationCount& cost) const {
  std::string text;
  switch (n.kind) {
    case Node::Kind::product: {
      if (n.coefficient != 1) {
        text = double_literal(n.coefficient);
        cost.multiplications += 1;
      }
      for (int f : n.factors) text += (text.empty() ? "" : " * ") + canonical_[f].name;
      cost.multiplications += static_cast<long>(n.factors.size()) - 1;
      return text;
    }
    case Node::Kind::reciprocal_power:
      cost.divisions += 1;
      return "1.0 / " + canonical_[n.factors[0]].name;
    case Node::Kind::sum: {
      for (std::size_t i = 0; i < n.terms.size(); ++i) {
        const std::string& name = canonical_[n.terms[i].first].name;
        if (i == 0)
          text = (n.terms[i].second ? "-" : "") + name;
        else
          text += (n.terms[i].second ? " - " : " + ") + name;
      }
      cost.additions += static_cast<long>(n.terms.size()) - 1;
      if (n.constant != 0) {
        text += (n.constant < 0 ? " - " : " + ") + double_literal(std::fabs(n.constant));
        cost.additions += 1;
      }
      return text;
    }
    default: return n.name;
  }
}

std::string StraightLineProgram::emit(int phase, const std::string& indent) const {
  ScopedTimer timer(program_timing().emit_seconds);
  std::string out;
  for (const std::string& st : statement_text_[phase]) out += indent + st + "\n";
  for (const auto& [ref, output] : canonical_outputs_) {
    if (output.phase != phase) continue;
    std::string value = canonical_text(ref);
    for (const std::string& target : output.targets) out += indent + target + " = " + value + ";\n";
  }
  return out;
}

bool StraightLineProgram::uses(const std::string& input_expression) const {
  for (const auto& n : canonical_)
    if (n.kind == Node::Kind::input && n.input_expression == input_expression && !n.name.empty()) {
      // reachable inputs are the ones some emitted statement or output references
      for (const auto& m : canonical_)
        if (!m.name.empty() && m.kind != Node::Kind::input) {
          for (int f : m.factors)
            if (canonical_[f].input_expression == input_expression && canonical_[f].kind == Node::Kind::input) return true;
          for (const auto& t : m.terms)
            if (canonical_[t.first].input_expression == input_expression && canonical_[t.first].kind == Node::Kind::input)
              return true;
        }
      for (const auto& [ref, output] : canonical_outputs_)
        if (ref.node >= 0 && canonical_[ref.node].kind == Node::Kind::input &&
            canonical_[ref.node].input_expression == input_expression)
          return true;
    }
  return false;
}

}  // namespace recoverdyn::codegen
