#include "generator/codegen/numeric_blocks.hpp"

#include "generator/codegen/support/support_text.hpp"

namespace recoverdyn::codegen {

std::string ldlt_source() { return support_text::ldlt; }

std::string tree_ltdl_source() { return support_text::tree_ltdl; }

std::string base_definite_source() { return support_text::base_definite; }

std::string free_floating_source() {
  return std::string(support_text::eliminate_base) + support_text::base_definite + "\n" + support_text::base_inverse;
}

std::string christoffel_source() { return support_text::christoffel; }

std::string failure_recovery_source() { return support_text::failure_recovery; }

OperationCount ldlt_factor_count(int n) {
  OperationCount c;
  for (int j = 0; j < n; ++j) {
    c.multiplications += 2 * j + (n - 1 - j) * (j + 1);
    c.additions += j + (n - 1 - j) * j;
    c.divisions += 1;
  }
  return c;
}

OperationCount ldlt_solve_count(int n) {
  OperationCount c;
  c.multiplications = static_cast<long>(n) * (n - 1);
  c.additions = static_cast<long>(n) * (n - 1);
  c.divisions = n;
  return c;
}

namespace {
// Number of proper ancestors of row k.
long depth(const std::vector<int>& lambda, int k) {
  long d = 0;
  for (int i = lambda[static_cast<std::size_t>(k)]; i >= 0; i = lambda[static_cast<std::size_t>(i)]) ++d;
  return d;
}
}  // namespace

OperationCount tree_ltdl_factor_count(const std::vector<int>& lambda) {
  OperationCount c;
  for (int k = 0; k < static_cast<int>(lambda.size()); ++k) {
    c.divisions += 1;
    for (int i = lambda[static_cast<std::size_t>(k)]; i >= 0; i = lambda[static_cast<std::size_t>(i)]) {
      const long inner = depth(lambda, i) + 1;
      c.multiplications += 1 + inner;
      c.additions += inner;
    }
  }
  return c;
}

OperationCount tree_ltdl_solve_count(const std::vector<int>& lambda) {
  OperationCount c;
  for (int k = 0; k < static_cast<int>(lambda.size()); ++k) {
    const long d = depth(lambda, k);
    c.multiplications += 2 * d;
    c.additions += 2 * d;
    c.divisions += 1;
  }
  return c;
}

OperationCount eliminate_base_count(int base_dim, int dof) {
  OperationCount c;
  c.divisions = base_dim == 6 ? 2 : 2;
  if (base_dim == 6) {
    c.multiplications = 3 + 9 + 18 + 3 + 6 + static_cast<long>(dof) * (6 + 9 + 3 + 6);
    c.additions = 6 + 9 + 4 + static_cast<long>(dof) * (9 + 6 + 9);
  } else {
    c.multiplications = 2 + 3 + static_cast<long>(dof) * (3 + 2 + 2);
    c.additions = 2 + static_cast<long>(dof) * (4);
  }
  long pairs = static_cast<long>(dof) * (dof + 1) / 2;
  c.multiplications += pairs * base_dim;
  c.additions += pairs * base_dim;
  return c;
}

OperationCount base_inverse_count(int base_dim) {
  OperationCount c;
  c.divisions = 2;
  c.multiplications = base_dim == 6 ? 3 + 9 + 18 + 3 + 6 : 3 + 2;
  c.additions = base_dim == 6 ? 6 + 9 + 2 : 2;
  return c;
}

OperationCount base_definite_count(int base_dim) {
  OperationCount c;
  c.multiplications = base_dim == 6 ? 4 : 2;
  return c;
}

OperationCount base_solve_count(int base_dim) {
  OperationCount c;
  c.multiplications = base_dim == 6 ? 6 + 9 + 3 + 6 : 5;
  c.additions = base_dim == 6 ? 9 + 6 + 9 : 4;
  return c;
}

OperationCount reduced_inertia_derivative_count(int base_dim, int dof) {
  OperationCount c;
  c.multiplications = static_cast<long>(base_dim) * dof * base_dim;
  c.additions = static_cast<long>(base_dim) * dof * base_dim;
  long pairs = static_cast<long>(dof) * (dof + 1) / 2;
  c.multiplications += pairs * 2 * base_dim;
  c.additions += pairs * 2 * base_dim;
  return c;
}

OperationCount christoffel_from_derivatives_count(int dof) {
  OperationCount c;
  long n3 = static_cast<long>(dof) * dof * dof;
  c.multiplications = n3;
  c.additions = 2 * n3;
  return c;
}

OperationCount coriolis_from_christoffel_count(int dof) { return matrix_vector_count(dof * dof, dof); }

OperationCount failure_recovery_law_count(int dof) {
  OperationCount c;
  long m = dof - 1;
  c.divisions = m;
  c.multiplications = m * m + m + 2 * m + m * m + 2;  // + the relative singular test (sqrt below)
  c.function_calls = 1;
  c.additions = m * m + m + 2 * m + m * m;
  return c;
}

OperationCount matrix_vector_count(int rows, int cols) {
  OperationCount c;
  c.multiplications = static_cast<long>(rows) * cols;
  c.additions = static_cast<long>(rows) * cols;
  return c;
}

}  // namespace recoverdyn::codegen
