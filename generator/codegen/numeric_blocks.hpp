// The fixed-size numeric building blocks the emitted kernels share (written once into each
// generated source's anonymous namespace): L D L^T factorization and solve, elimination of a
// free-floating base by momentum conservation (Schur complement), derivatives of the reduced
// inertia, Christoffel symbols from inertia derivatives and the failure-recovery reduction of
// paper 1 eqs. (9)-(12). No heap, no virtual calls; sizes are compile-time constants.
// Each block comes with its operation count, from its loop bounds.
#pragma once

#include "generator/codegen/operation_count.hpp"

#include <string>
#include <vector>

namespace recoverdyn::codegen {

// Source text (generator/codegen/support/*.inc, embedded at build time). Requires `dof` (and, for the free-floating blocks, `base_dim` and `full_dim`)
// as constexpr ints and `Status` in scope.
std::string ldlt_source();
std::string tree_ltdl_source();            // Featherstone's L^T D L over the rows' parent array
std::string free_floating_source();        // eliminate_base, reduced_inertia_derivative, base_definite
std::string base_definite_source();        // base_definite alone
std::string christoffel_source();           // christoffel_from_derivatives
std::string failure_recovery_source();      // reduce_failed_joint, failure_recovery_law

OperationCount ldlt_factor_count(int n);
OperationCount ldlt_solve_count(int n);
// The tree factorization and solve for rows with parents `lambda` (operations from the depths).
OperationCount tree_ltdl_factor_count(const std::vector<int>& lambda);
OperationCount tree_ltdl_solve_count(const std::vector<int>& lambda);
OperationCount eliminate_base_count(int base_dim, int dof);
OperationCount base_inverse_count(int base_dim);  // BaseInverse of the free-floating source
OperationCount base_solve_count(int base_dim);
OperationCount base_definite_count(int base_dim);  // base_definite of the free-floating source
OperationCount reduced_inertia_derivative_count(int base_dim, int dof);  // one coordinate
OperationCount christoffel_from_derivatives_count(int dof);
OperationCount coriolis_from_christoffel_count(int dof);
OperationCount failure_recovery_law_count(int dof);
OperationCount matrix_vector_count(int rows, int cols);  // y = A x (+ b)

}  // namespace recoverdyn::codegen
