#include "generator/codegen/straight_line_program.hpp"

#include "generator/codegen/cpp_writer.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace recoverdyn::codegen {

using namespace GiNaC;

StraightLineProgram::Ref StraightLineProgram::make_product(double coefficient, std::vector<int> factors, bool late) {
  Ref r;
  if (coefficient == 0) return r;  // literal 0
  if (factors.empty()) {
    r.literal = coefficient;
    return r;
  }
  r.negated = coefficient < 0;
  double magnitude = std::fabs(coefficient);
  if (magnitude == 1 && factors.size() == 1) {
    r.node = factors[0];
    return r;
  }
  Node n;
  n.kind = Node::Kind::product;
  n.coefficient = magnitude;
  n.factors = std::move(factors);
  n.late = late;
  r.node = static_cast<int>(nodes_.size());
  nodes_.push_back(std::move(n));
  return r;
}

namespace {
// Adds the lifetime of the object to a seconds counter.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& seconds) : seconds_(seconds), start_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

ProgramTiming& program_timing() {
  static ProgramTiming timing;
  return timing;
}

StraightLineProgram::StraightLineProgram(const std::vector<ProgramInput>& inputs,
                                         const std::vector<ProgramOutput>& outputs,
                                         const std::string& temporary_prefix,
                                         const std::vector<std::pair<symbol, ex>>& bindings) {
  ScopedTimer timer(program_timing().cse_seconds);
  std::vector<symbol> symbols;
  for (const auto& in : inputs) symbols.push_back(in.symbol);
  for (const auto& b : bindings) symbols.push_back(b.first);
  std::vector<ex> values;
  for (const auto& b : bindings) values.push_back(b.second);
  for (const auto& out : outputs) values.push_back(out.value);
  ExpressionTape tape(symbols, values);
  const std::size_t first_output = bindings.size();

  const auto& ops = tape.ops();
  std::vector<Ref> slot(ops.size());
  // x^k for k >= 1 by repeated squaring; every intermediate power is a shared node.
  std::function<int(int, long)> power = [&](int base, long k) -> int {
    if (k == 1) return base;
    bool late = nodes_[base].late;
    if (k % 2 == 0) {
      int half = power(base, k / 2);
      return make_product(1, {half, half}, late).node;
    }
    if (k == 3) return make_product(1, {base, base, base}, late).node;
    return make_product(1, {power(base, k - 1), base}, late).node;
  };

  for (std::size_t i = 0; i < ops.size(); ++i) {
    const TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::constant: {
        Ref r;
        r.literal = op.value;
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::input: {
        Node n;
        if (static_cast<std::size_t>(op.input) < inputs.size()) {
          n.kind = Node::Kind::input;
          n.input_expression = inputs[op.input].expression;
          n.name = n.input_expression;
          n.late = inputs[op.input].late;
        } else {
          n.kind = Node::Kind::binding;  // resolved below, once its expression is compiled
          n.binding = op.input - static_cast<int>(inputs.size());
        }
        Ref r;
        r.node = static_cast<int>(nodes_.size());
        nodes_.push_back(std::move(n));
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::mul: {
        double coefficient = 1;
        std::vector<int> factors;
        bool late = false;
        for (int a : op.args) {
          const Ref& r = slot[a];
          if (r.node < 0) {
            coefficient *= r.literal;
            continue;
          }
          if (r.negated) coefficient = -coefficient;
          factors.push_back(r.node);
          late = late || nodes_[r.node].late;
        }
        slot[i] = make_product(coefficient, std::move(factors), late);
        break;
      }
      case TapeOp::Kind::add: {
        Node n;
        n.kind = Node::Kind::sum;
        for (int a : op.args) {
          const Ref& r = slot[a];
          if (r.node < 0) {
            n.constant += r.literal;
            continue;
          }
          n.terms.emplace_back(r.node, r.negated);
          n.late = n.late || nodes_[r.node].late;
        }
        Ref r;
        if (n.terms.empty()) {
          r.literal = n.constant;
        } else if (n.terms.size() == 1 && n.constant == 0) {
          r.node = n.terms[0].first;
          r.negated = n.terms[0].second;
        } else {
          bool all_subtracted = n.constant <= 0;
          for (const auto& t : n.terms) all_subtracted = all_subtracted && t.second;
          if (all_subtracted) {  // -a - b - 1  ->  -(a + b + 1)
            for (auto& t : n.terms) t.second = false;
            n.constant = -n.constant;
            r.negated = true;
          }
          r.node = static_cast<int>(nodes_.size());
          nodes_.push_back(std::move(n));
        }
        slot[i] = r;
        break;
      }
      case TapeOp::Kind::pow: {
        Ref base = slot[op.args[0]];
        if (base.node < 0) throw std::logic_error("codegen: unfolded constant power");
        long k = op.exponent;
        Ref r;
        if (k == 0) {
          r.literal = 1;
        } else {
          int positive = power(base.node, k > 0 ? k : -k);
          r.negated = base.negated && (k % 2 != 0);
          if (k > 0) {
            r.node = positive;
          } else {
            Node n;
            n.kind = Node::Kind::reciprocal_power;
            n.factors = {positive};
            n.late = nodes_[positive].late;
            r.node = static_cast<int>(nodes_.size());
            nodes_.push_back(std::move(n));
          }
        }
        slot[i] = r;
        break;
      }
    }
  }

  // Bindings: a placeholder becomes an alias of its value's node, or a copy statement when the
  // value is negated or a literal.
  for (Node& n : nodes_) {
    if (n.kind != Node::Kind::binding) continue;
    Ref r = slot[tape.output_slots()[n.binding]];
    if (r.node >= 0 && !r.negated) {
      n.kind = Node::Kind::alias;
      n.factors = {r.node};
    } else {
      n.kind = Node::Kind::copy;
      n.value = r;
    }
  }

  for (std::size_t k = 0; k < outputs.size(); ++k)
    outputs_.emplace_back(slot[tape.output_slots()[first_output + k]], outputs[k]);

  // Canonical form, independent of GiNaC's operand order.
  canonical_of_.assign(nodes_.size(), -2);
  canonical_cache_.assign(nodes_.size(), CanonicalRef{});
  std::vector<int> roots;
  for (const auto& [r, output] : outputs_) {
    CanonicalRef c = canonical(r);
    if (c.node >= 0) {
      if (output.phase == 0 && canonical_[c.node].late)
        throw std::logic_error("codegen: a phase-0 output depends on a late input");
      roots.push_back(c.node);
    }
    canonical_outputs_.emplace_back(c, output);
  }
  int next = 0;
  for (int id : post_order(roots)) {  // dependencies first
    CanonicalNode& n = canonical_[id];
    if (n.kind == Node::Kind::input) continue;
    n.phase = n.late ? 1 : 0;
    n.name = temporary_prefix + std::to_string(next++);
    OperationCount cost;
    std::string text = canonical_expression(n, cost);
    count_ += cost;
    statement_text_[n.phase].push_back(fmt::format("const double {} = {};", n.name, text));
    ++statements_;
  }
}

namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {  // splitmix64 step over the sequence
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h += 0x9e3779b97f4a7c15ULL;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}
std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}
std::uint64_t text_hash(const std::string& s) {
  std::uint64_t h = 0x243f6a8885a308d3ULL;
  for (unsigned char ch : s) h = mix(h, ch);
  return h;
}
}  // namespace

StraightLineProgram::CanonicalRef StraightLineProgram::canonical(const Ref& r) {
  if (r.node < 0) {
    CanonicalRef c;
    c.literal = r.literal;
    return c;
  }
  CanonicalRef c = canonical_node(r.node);
  if (r.negated) {
    if (c.node < 0)
      c.literal = -c.literal;
    else
      c.negated = !c.negated;
  }
  return c;
}

StraightLineProgram::CanonicalRef StraightLineProgram::intern(CanonicalNode n) {
  // A flipped sum negates its constant, and -0.0 has other bits than 0.0: without this an equal
  // sum would get another key whenever GiNaC happened to hand it over with the other sign.
  if (n.constant == 0) n.constant = 0.0;
  std::uint64_t key = mix(static_cast<std::uint64_t>(n.kind) + 1, text_hash(n.input_expression));
  key = mix(mix(key, bits(n.coefficient)), bits(n.constant));
  for (int f : n.factors) key = mix(key, canonical_[f].key);
  for (const auto& [t, minus] : n.terms) key = mix(mix(key, canonical_[t].key), minus ? 1 : 2);
  auto same = [&](const CanonicalNode& o) {
    return o.kind == n.kind && o.input_expression == n.input_expression && o.coefficient == n.coefficient &&
           o.constant == n.constant && o.factors == n.factors && o.terms == n.terms;
  };
  for (;; ++key) {  // a (practically impossible) key collision moves on to the next key
    auto it = by_key_.find(key);
    if (it == by_key_.end()) break;
    if (same(canonical_[it->second])) {
      CanonicalRef r;
      r.node = it->second;
      return r;
    }
  }
  n.key = key;
  for (int f : n.factors) n.late = n.late || canonical_[f].late;
  for (const auto& t : n.terms) n.late = n.late || canonical_[t.first].late;
  CanonicalRef r;
  r.node = static_cast<int>(canonical_.size());
  by_key_.emplace(key, r.node);
  canonical_.push_back(std::move(n));
  return r;
}

StraightLineProgram::CanonicalRef StraightLineProgram::canonical_node(int id) {
  if (canonical_of_[id] != -2) return canonical_cache_[id];
  const Node& n = nodes_[id];
  CanonicalRef result;
  auto by_key = [&](int a, int b) { return canonical_[a].key < canonical_[b].key; };
  switch (n.kind) {
    case Node::Kind::input: {
      CanonicalNode c;
      c.kind = Node::Kind::input;
      c.input_expression = n.input_expression;
      c.name = n.input_expression;
      c.late = n.late;
      result = intern(c);
      break;
    }
    case Node::Kind::alias: result = canonical_node(n.factors[0]); break;
    case Node::Kind::copy: result = canonical(n.value); break;
    case Node::Kind::binding: throw std::logic_error("codegen: unresolved binding");
    case Node::Kind::product: {
      double coefficient = n.coefficient;
      std::vector<int> factors;
      for (int f : n.factors) {
        CanonicalRef c = canonical_node(f);
        if (c.node < 0) {
          coefficient *= c.literal;
          continue;
        }
        if (c.negated) coefficient = -coefficient;
        factors.push_back(c.node);
      }
      std::sort(factors.begin(), factors.end(), by_key);
      if (coefficient == 0 || factors.empty()) {
        result.literal = factors.empty() ? coefficient : 0.0;
      } else if (std::fabs(coefficient) == 1 && factors.size() == 1) {
        result.node = factors[0];
        result.negated = coefficient < 0;
      } else {
        CanonicalNode c;
        c.kind = Node::Kind::product;
        c.coefficient = std::fabs(coefficient);
        c.factors = std::move(factors);
        result = intern(std::move(c));
        result.negated = coefficient < 0;
      }
      break;
    }
    case Node::Kind::reciprocal_power: {
      CanonicalRef base = canonical_node(n.factors[0]);
      if (base.node < 0) {
        result.literal = 1.0 / base.literal;
      } else {
        CanonicalNode c;
        c.kind = Node::Kind::reciprocal_power;
        c.factors = {base.node};
        result = intern(std::move(c));
        result.negated = base.negated;
      }
      break;
    }
    case Node::Kind::sum: {
      double constant = n.constant;
      std::vector<std::pair<int, bool>> terms;
      for (const auto& [t, minus] : n.terms) {
        CanonicalRef c = canonical_node(t);
        if (c.node < 0) {
          constant += minus ? -c.literal : c.literal;
          continue;
        }
        terms.emplace_back(c.node, minus != c.negated);
      }
      std::sort(terms.begin(), terms.end(), [&](const auto& a, const auto& b) {
        if (a.first != b.first) return canonical_[a.first].key < canonical_[b.first].key;
        return a.second < b.second;
      });
      if (terms.empty()) {
        result.literal = constant;
      } else if (terms.size() == 1 && constant == 0) {
        result.node = terms[0].first;
        result.negated = terms[0].second;
      } else {
        bool flip = terms[0].second;  // normalize: the first term is added
        if (flip) {
          for (auto& t : terms) t.second = !t.second;
          constant = -constant;
        }
        CanonicalNode c;
        c.kind = Node::Kind::sum;
        c.terms = std::move(terms);
        c.constant = constant;
        result = intern(std::move(c));
        result.negated = flip;
      }
      break;
    }
  }
  canonical_of_[id] = 1;
  canonical_cache_[id] = result;
  return result;
}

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
