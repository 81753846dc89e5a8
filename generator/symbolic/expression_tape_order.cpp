// The operand order of an ExpressionTape, made independent of the process.
//
// GiNaC hands over the operands of a sum or product in the order of hash values that include
// object addresses, so the order changes with address-space randomization; and for an integer
// power of a sum it picks the sum's sign from its first term in that order ((a-b)^2 in one run,
// (b-a)^2 with the same value in the next; an odd power also moves a -1 into the product around
// it). Floating-point sums and products depend on the order of their operands, so evaluating the
// tape in GiNaC's order would round differently from run to run (and so would the constants that
// the code generator folds from it).
//
// Every slot gets a key that both choices leave unchanged: a hash of its kind and its operands'
// keys, with the sign factored out (value = sign * canonical value; a factor of magnitude 1 does
// not count). The operands of every sum and product are then put in key order. A sign variant of
// a sum evaluates its terms in the same order with every sign flipped, which IEEE arithmetic
// rounds to the exact negation, so the outputs are the same bits in every run.
#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"

#include <algorithm>
#include <unordered_set>

namespace recoverdyn {

using namespace GiNaC;

namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdULL;
}

std::uint64_t text_hash(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

enum Tag : std::uint64_t { tag_input = 1, tag_constant, tag_add, tag_mul, tag_pow };

}  // namespace

void ExpressionTape::order_operands_canonically() { keys_ = order_operands_canonically_in(ops_); }

std::vector<std::uint64_t> order_operands_canonically_in(std::vector<TapeOp>& ops) {
  std::vector<std::uint64_t> keys(ops.size(), 0);
  std::vector<int> sign(ops.size(), 1);
  const std::uint64_t unit_key = mix(tag_constant, text_hash("1"));
  auto by_key = [&](int a, int b) { return keys[a] < keys[b]; };
  for (std::size_t i = 0; i < ops.size(); ++i) {  // operands precede their users
    TapeOp& op = ops[i];
    switch (op.kind) {
      case TapeOp::Kind::input:
        keys[i] = mix(tag_input, static_cast<std::uint64_t>(op.input));
        break;
      case TapeOp::Kind::constant: {
        // The printed form is canonical; without its leading minus it is the same for c and -c.
        const bool negative = to_text(op.exact).rfind('-', 0) == 0;
        sign[i] = negative ? -1 : 1;
        keys[i] = mix(tag_constant, text_hash(to_text(negative ? ex(-op.exact) : op.exact)));
        break;
      }
      case TapeOp::Kind::add: {
        std::stable_sort(op.args.begin(), op.args.end(), by_key);
        sign[i] = sign[op.args.front()];  // the leading term is taken positive
        std::uint64_t h = tag_add;
        for (int a : op.args) h = mix(mix(h, keys[a]), sign[a] == sign[i] ? 1 : 2);
        keys[i] = h;
        break;
      }
      case TapeOp::Kind::mul: {
        std::stable_sort(op.args.begin(), op.args.end(), by_key);
        std::uint64_t h = tag_mul;
        int counted = 0, last = -1;
        for (int a : op.args) {
          sign[i] *= sign[a];
          if (keys[a] == unit_key) continue;  // -1 * x has the key of x
          h = mix(h, keys[a]);
          ++counted;
          last = a;
        }
        keys[i] = counted == 1 ? keys[last] : h;
        break;
      }
      case TapeOp::Kind::pow: {
        const int base = op.args.front();
        sign[i] = (op.exponent % 2 != 0) ? sign[base] : 1;
        keys[i] = mix(mix(tag_pow, keys[base]), static_cast<std::uint64_t>(op.exponent));
        break;
      }
    }
  }
  return keys;
}

std::size_t ExpressionTape::node_count() const {
  // -x (a product -1 * x) is x up to sign: not a node of its own.
  std::unordered_set<std::uint64_t> leaves, distinct;
  for (std::size_t i = 0; i < ops_.size(); ++i)
    if (ops_[i].kind == TapeOp::Kind::input || ops_[i].kind == TapeOp::Kind::constant) leaves.insert(keys_[i]);
  for (std::size_t i = 0; i < ops_.size(); ++i)
    if (!leaves.count(keys_[i])) distinct.insert(keys_[i]);
  return distinct.size();
}

}  // namespace recoverdyn
