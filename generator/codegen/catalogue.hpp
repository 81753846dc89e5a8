// The kernel catalogue (runtime/model/kernel_catalogue.def) as data for the generator: every
// kernel's name, result, arguments with their sizes, whether the runtime table carries it. The
// builders take their public kernels' signatures from here (catalogue_spec), the header prints
// the declarations from those signatures and the <robot>_kernel_table.cpp adapter is printed
// from the rows, so the three can not drift apart.
#pragma once

#include "generator/codegen/kernel_builders.hpp"
#include "generator/codegen/kernel_spec.hpp"

#include <string>
#include <vector>

namespace recoverdyn::codegen {

enum class Dimension {
  one,
  three,
  dof,
  reduced,
  dof_squared,
  link_count,
  full,
  base_linear,
  base_angular,
  motors,
  end_effector_count,  // E, the named end effectors
  end_effector_rows    // 3 E, their stacked Jacobians
};

struct CatalogueArgument {
  KernelArgument::Kind kind;
  const char* name;
  Dimension rows = Dimension::one, cols = Dimension::one;
  const char* doc = "";
};

struct CatalogueRow {
  bool in_table = false;  // a KernelTable / RecoveryKernels field
  bool per_pair = false;  // one kernel per failure-recovery pair
  const char* name;
  const char* joint_word = "";  // per pair: <name>_failed_<i>_<joint_word>_<j>
  const char* return_type;      // "void", "double", "Status"
  std::vector<CatalogueArgument> args;
  const char* doc;
};

// Every row, in the order of kernel_catalogue.def.
const std::vector<CatalogueRow>& kernel_catalogue();
// The row of `name`; std::logic_error when the catalogue has none.
const CatalogueRow& catalogue_row(const std::string& name);

// The sizes a robot gives the catalogue's dimensions.
struct RobotSizes {
  int dof = 0, link_count = 0, base_linear = 0, base_angular = 0, motors = 0;
  int end_effectors = 0;  // named end effectors (0: the description has none)
};
int resolve(Dimension d, const RobotSizes& sizes);

// Name of a per-pair kernel for one pair.
std::string pair_kernel_name(const CatalogueRow& row, const FailurePair& pair);
// A kernel with the row's name (per pair: for `pair`), result and arguments at the robot's sizes,
// each argument documented as in the catalogue; the builder adds the documentation, body and count.
KernelSpec catalogue_spec(const std::string& name, const RobotSizes& sizes, const FailurePair* pair = nullptr);
// Replaces the documentation of argument `argument` (std::logic_error if k has none such).
void document_argument(KernelSpec& k, const std::string& argument, const std::string& doc);

// Is `k` (a public kernel) the catalogue row it names, argument for argument? Empty when it
// is, else what differs.
std::string catalogue_mismatch(const KernelSpec& k, const RobotSizes& sizes, const std::vector<FailurePair>& pairs);

}  // namespace recoverdyn::codegen
