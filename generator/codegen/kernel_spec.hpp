// One emitted function: its signature (from which the header declaration, the definition,
// the std::array and Eigen overloads and the KernelTable wrapper are all written), its
// documentation, its body and its operation count.
#pragma once

#include "generator/codegen/operation_count.hpp"

#include <string>
#include <vector>

namespace recoverdyn::codegen {

struct KernelArgument {
  enum class Kind {
    input_array,   // const double* name (rows x cols values)
    output_array,  // double* name
    scalar,        // double name
    parameters,    // const Parameters& p (defaults to the description's values)
    threshold,     // double singular_threshold (defaults to default_singular_threshold)
  };
  Kind kind = Kind::input_array;
  std::string name;
  int rows = 0, cols = 1;  // arrays: row-major rows x cols
  std::string doc;
};

struct KernelSpec {
  std::string name;
  std::string doc;                  // what it computes, with paper equation numbers
  std::string return_type = "void";  // "void", "Status" or "double"
  std::vector<KernelArgument> args;
  std::string body;                 // statements, indented by two spaces
  OperationCount count;
  bool is_public = true;            // false: a helper in the source's anonymous namespace
};

// "const double* q, double* H, const Parameters& p" (definition: unused names commented out)
std::string definition_parameters(const KernelSpec& k);
// Declaration with default arguments, for the header.
std::string declaration_parameters(const KernelSpec& k);
// The full definition: comment, signature, body.
std::string definition_text(const KernelSpec& k);
// Header declaration with its documentation comment and operation count.
std::string declaration_text(const KernelSpec& k);
// inline overload taking std::array<double, N> for every array argument.
std::string std_array_overload(const KernelSpec& k);
// inline overload taking Eigen::Matrix (row-major for matrices) for every array argument.
std::string eigen_overload(const KernelSpec& k);

}  // namespace recoverdyn::codegen
