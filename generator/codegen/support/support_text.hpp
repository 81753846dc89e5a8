// The numeric support code written once into each generated source's anonymous namespace, as
// text. The code itself lives in the .inc files of this directory as real C++ (compiled and
// tested by tests/codegen/test_support_code.cpp); cmake/EmbedText.cmake turns each file into the
// constant of its name at configure time, byte for byte. The files expect `dof` (and, for the
// free-floating blocks, `base_dim` and `full_dim`) as constexpr ints, `Status` and <cmath> in scope.
#pragma once

namespace recoverdyn::codegen::support_text {

extern const char* const ldlt;              // ldlt_factor<n>, ldlt_solve<n>
extern const char* const tree_ltdl;         // tree_ltdl_factor<n>, tree_ltdl_solve<n> (kinematic trees)
extern const char* const eliminate_base;    // Schur complement of the free-floating base
extern const char* const base_definite;     // H_bb definiteness from the closed-form by-products
extern const char* const base_inverse;      // BaseInverse, base_inverse, base_solve, reduced_inertia_derivative
extern const char* const christoffel;       // christoffel_from_derivatives
extern const char* const failure_recovery;  // reduce_failed_joint, failure_recovery_law (paper 1 eqs. 8-12)

}  // namespace recoverdyn::codegen::support_text
