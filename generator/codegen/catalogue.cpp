#include "generator/codegen/catalogue.hpp"

#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace recoverdyn::codegen {

namespace {

using Kind = KernelArgument::Kind;

std::vector<CatalogueRow> read_catalogue() {
  std::vector<CatalogueRow> rows;
#define KERNEL_IN(name, rows, cols, doc) CatalogueArgument{Kind::input_array, #name, Dimension::rows, Dimension::cols, doc}
#define KERNEL_OUT(name, rows, cols, doc) CatalogueArgument{Kind::output_array, #name, Dimension::rows, Dimension::cols, doc}
#define KERNEL_SCALAR(name, doc) CatalogueArgument{Kind::scalar, #name, Dimension::one, Dimension::one, doc}
#define KERNEL_PARAMETERS CatalogueArgument{Kind::parameters, "p", Dimension::one, Dimension::one, ""}
#define KERNEL_THRESHOLD                                                                      \
  CatalogueArgument{Kind::threshold, "singular_threshold", Dimension::one, Dimension::one, \
                    "|h_ij| below it times sqrt(|h_ii h_jj|): Status::singular, zeros"}
#define RECOVERDYN_EXPAND(...) __VA_ARGS__
#define RECOVERDYN_RESULT_void "void"
#define RECOVERDYN_RESULT_double "double"
#define RECOVERDYN_RESULT_status "Status"
#define RECOVERDYN_KERNEL(scope, name, result, arguments, doc) \
  rows.push_back({std::string(#scope) == "table", false, #name, "", RECOVERDYN_RESULT_##result, {RECOVERDYN_EXPAND arguments}, doc});
#define RECOVERDYN_PAIR_KERNEL(scope, name, joint_word, result, arguments, doc)                                     \
  rows.push_back({std::string(#scope) == "table", true, #name, #joint_word, RECOVERDYN_RESULT_##result, {RECOVERDYN_EXPAND arguments}, \
                  doc});
#include "runtime/model/kernel_catalogue.def"
#undef RECOVERDYN_KERNEL
#undef RECOVERDYN_PAIR_KERNEL
#undef RECOVERDYN_RESULT_void
#undef RECOVERDYN_RESULT_double
#undef RECOVERDYN_RESULT_status
#undef RECOVERDYN_EXPAND
#undef KERNEL_IN
#undef KERNEL_OUT
#undef KERNEL_SCALAR
#undef KERNEL_PARAMETERS
#undef KERNEL_THRESHOLD
  return rows;
}

std::string signature_text(const KernelSpec& k) {
  std::string s = k.return_type + " " + k.name + "(";
  for (std::size_t i = 0; i < k.args.size(); ++i) {
    const KernelArgument& a = k.args[i];
    s += fmt::format("{}{}:{}[{}x{}]", i ? ", " : "", static_cast<int>(a.kind), a.name, a.rows, a.cols);
  }
  return s + ")";
}

}  // namespace

const std::vector<CatalogueRow>& kernel_catalogue() {
  static const std::vector<CatalogueRow> rows = read_catalogue();
  return rows;
}

const CatalogueRow& catalogue_row(const std::string& name) {
  for (const auto& row : kernel_catalogue())
    if (name == row.name) return row;
  throw std::logic_error("codegen: kernel '" + name + "' is not in runtime/model/kernel_catalogue.def");
}

int resolve(Dimension d, const RobotSizes& s) {
  switch (d) {
    case Dimension::one: return 1;
    case Dimension::three: return 3;
    case Dimension::dof: return s.dof;
    case Dimension::reduced: return s.dof - 1;
    case Dimension::dof_squared: return s.dof * s.dof;
    case Dimension::link_count: return s.link_count;
    case Dimension::full: return s.base_linear + s.base_angular + s.dof;
    case Dimension::base_linear: return s.base_linear;
    case Dimension::base_angular: return s.base_angular;
    case Dimension::motors: return s.motors;
    case Dimension::end_effector_count: return s.end_effectors;
    case Dimension::end_effector_rows: return 3 * s.end_effectors;
  }
  return 0;
}

std::string pair_kernel_name(const CatalogueRow& row, const FailurePair& pair) {
  return fmt::format("{}_failed_{}_{}_{}", row.name, identifier(pair.failed_name), row.joint_word,
                     identifier(pair.sacrificed_name));
}

KernelSpec catalogue_spec(const std::string& name, const RobotSizes& sizes, const FailurePair* pair) {
  const CatalogueRow& row = catalogue_row(name);
  if (row.per_pair != (pair != nullptr))
    throw std::logic_error("codegen: kernel '" + name + "' is " + (row.per_pair ? "" : "not ") + "per pair");
  KernelSpec k;
  k.name = pair ? pair_kernel_name(row, *pair) : row.name;
  k.return_type = row.return_type;
  for (const auto& a : row.args) {
    const bool array = a.kind == Kind::input_array || a.kind == Kind::output_array;
    k.args.push_back({a.kind, a.name, array ? resolve(a.rows, sizes) : 0, array ? resolve(a.cols, sizes) : 0, a.doc});
  }
  return k;
}

void document_argument(KernelSpec& k, const std::string& argument, const std::string& doc) {
  for (auto& a : k.args)
    if (a.name == argument) {
      a.doc = doc;
      return;
    }
  throw std::logic_error("codegen: kernel " + k.name + " has no argument " + argument);
}

std::string catalogue_mismatch(const KernelSpec& k, const RobotSizes& sizes, const std::vector<FailurePair>& pairs) {
  for (const auto& row : kernel_catalogue()) {
    if (!row.per_pair && k.name == row.name) {
      const KernelSpec expected = catalogue_spec(row.name, sizes);
      const std::string a = signature_text(k), b = signature_text(expected);
      return a == b ? "" : "built " + a + ", catalogue " + b;
    }
    if (row.per_pair)
      for (const auto& pair : pairs)
        if (k.name == pair_kernel_name(row, pair)) {
          const KernelSpec expected = catalogue_spec(row.name, sizes, &pair);
          const std::string a = signature_text(k), b = signature_text(expected);
          return a == b ? "" : "built " + a + ", catalogue " + b;
        }
  }
  return "kernel " + k.name + " is not in the catalogue";
}

}  // namespace recoverdyn::codegen
