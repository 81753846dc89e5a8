// StraightLineProgram's canonical form: structural keys independent of GiNaC's operand order,
// sorted operands, sign-normalized sums, and equal nodes merged (see straight_line_program.hpp).
#include "generator/codegen/straight_line_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace recoverdyn::codegen {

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

}  // namespace recoverdyn::codegen
