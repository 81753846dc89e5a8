#include "generator/codegen/kernel_table_emitter.hpp"

#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

namespace {

using Kind = KernelArgument::Kind;

const KernelSpec* built(const RobotKernels& k, const std::string& name) {
  for (const auto& kernel : k.kernels)
    if (kernel.name == name) return &kernel;
  return nullptr;
}

// The runtime's spelling of a catalogue argument (kernel_table.hpp) and of passing it on.
std::string runtime_parameter(const KernelArgument& a) {
  switch (a.kind) {
    case Kind::input_array: return "const double* " + a.name;
    case Kind::output_array: return "double* " + a.name;
    case Kind::scalar: return "double " + a.name;
    case Kind::parameters: return "const double* " + a.name;
    case Kind::threshold: return "double " + a.name;
  }
  return a.name;
}

// `static RETURN table_NAME(runtime arguments) { forward to NAME }`
std::string wrapper(const KernelSpec& k) {
  std::string params, call;
  for (const auto& a : k.args) {
    params += (params.empty() ? "" : ", ") + runtime_parameter(a);
    call += (call.empty() ? "" : ", ") + (a.kind == Kind::parameters ? "parameters_from(" + a.name + ")" : a.name);
  }
  call = k.name + "(" + call + ")";
  if (k.return_type == "void") return fmt::format("void table_{}({}) {{ {}; }}\n", k.name, params, call);
  if (k.return_type == "double") return fmt::format("double table_{}({}) {{ return {}; }}\n", k.name, params, call);
  return fmt::format("runtime::KernelStatus table_{}({}) {{ return {} == Status::ok ? runtime::KernelStatus::ok : "
                     "runtime::KernelStatus::singular; }}\n",
                     k.name, params, call);
}

// Names, defaults and the array -> Parameters conversion.
std::string parameter_block(const RobotDescription& robot) {
  const auto& names = robot.symbol_order;
  if (names.empty())
    return "// No design parameters.\nParameters parameters_from(const double* /*p*/) { return Parameters{}; }\n\n";
  std::string list, defaults, assign;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string field = identifier(names[k]);
    list += fmt::format("{}\"{}\"", k ? ", " : "", field);
    defaults += fmt::format("{}Parameters{{}}.{}", k ? ", " : "", field);
    assign += fmt::format("    v.{} = p[{}];\n", field, k);
  }
  return fmt::format(
      "// Design parameters in the order of Parameters' fields; the runtime passes their values as an array\n"
      "// (nullptr: the description's defaults).\n"
      "constexpr int parameter_count = {};\n"
      "const char* const parameter_names[parameter_count] = {{{}}};\n"
      "const double parameter_defaults[parameter_count] = {{{}}};\n\n"
      "Parameters parameters_from(const double* p) {{\n  Parameters v;\n  if (p) {{\n{}  }}\n  return v;\n}}\n\n",
      names.size(), list, defaults, assign);
}

// The tree's parent array (only for a tree: the runtime reads nullptr as a serial chain) and the
// named end effectors.
std::string structure_block(const RobotDescription& robot) {
  std::string s;
  if (robot.is_tree()) {
    std::string parents;
    for (std::size_t k = 0; k < robot.links.size(); ++k) parents += fmt::format("{}{}", k ? ", " : "", robot.parent(k));
    s += fmt::format("// Kinematic tree: the link each joint is mounted on (-1: the base).\n"
                     "constexpr int link_parents[link_count] = {{{}}};\n\n",
                     parents);
  }
  if (!robot.end_effectors.empty()) {
    std::string names, links;
    for (std::size_t e = 0; e < robot.end_effectors.size(); ++e) {
      names += fmt::format("{}\"{}\"", e ? ", " : "", robot.end_effectors[e].name);
      links += fmt::format("{}{}", e ? ", " : "", robot.end_effectors[e].link);
    }
    s += fmt::format("// Named end effectors (the rows of end_effectors) and the link each is on.\n"
                     "constexpr int end_effector_count = {};\n"
                     "const char* const end_effector_names[end_effector_count] = {{{}}};\n"
                     "constexpr int end_effector_links[end_effector_count] = {{{}}};\n\n",
                     robot.end_effectors.size(), names, links);
  }
  return s;
}

}  // namespace

RobotSizes robot_sizes(const RobotDescription& robot, const RobotKernels& k, int dof, int link_count) {
  RobotSizes s;
  s.dof = dof;
  s.link_count = link_count;
  s.base_angular = k.base_dim == 6 ? 3 : k.base_dim == 3 ? 1 : 0;
  s.base_linear = k.base_dim - s.base_angular;
  s.motors = k.flexible ? static_cast<int>(robot.links.size()) : 0;
  s.end_effectors = static_cast<int>(robot.end_effectors.size());
  return s;
}

std::string kernel_table_source(const RobotDescription& robot, const RobotKernels& k, const std::string& ns,
                                const std::string& label) {
  std::string s = comment_block(ns + ": the runtime's KernelTable, every kernel of runtime/model/kernel_catalogue.def "
                                     "this robot has, with the design parameters passed as an array. Generated from " +
                                label + "; do not edit.");
  s += fmt::format("#include \"{0}.hpp\"\n#include \"runtime/model/kernel_table.hpp\"\n\n"
                   "namespace recoverdyn::generated::{0} {{\n\nconst runtime::KernelTable& kernel_table();\n\n"
                   "namespace {{\n\n",
                   ns);
  s += parameter_block(robot);
  s += structure_block(robot);
  std::string fill, recovery;
  for (const auto& row : kernel_catalogue()) {
    if (!row.in_table || row.per_pair) continue;
    const KernelSpec* kernel = built(k, row.name);
    if (!kernel) continue;
    s += wrapper(*kernel);
    fill += fmt::format("    t.{0} = &table_{0};\n", row.name);
  }
  int pairs = 0;
  for (const auto& pair : k.failure_pairs) {
    std::string fields;
    for (const auto& row : kernel_catalogue()) {
      if (!row.in_table || !row.per_pair) continue;
      const KernelSpec* kernel = built(k, pair_kernel_name(row, pair));
      if (!kernel) continue;
      s += wrapper(*kernel);
      fields += fmt::format("    recovery[{}].{} = &table_{};\n", pairs, row.name, kernel->name);
    }
    if (fields.empty()) continue;
    recovery += fmt::format("    recovery[{0}].failed = {1};\n    recovery[{0}].sacrificed = {2};\n", pairs, pair.failed,
                            pair.sacrificed) +
                fields;
    ++pairs;
  }
  const char* base = robot.base.mode == BaseMode::fixed                 ? "fixed"
                     : robot.base.mode == BaseMode::free_floating       ? "free_floating"
                     : robot.base.mode == BaseMode::attitude_controlled ? "attitude_controlled"
                                                                        : "floating";
  s += "\n}  // namespace\n\nconst runtime::KernelTable& kernel_table() {\n"
       "  static const runtime::KernelTable table = [] {\n    runtime::KernelTable t;\n"
       "    t.name = robot_name;\n    t.dof = dof;\n    t.coordinate_names = coordinate_names;\n";
  s += fmt::format("    t.planar = {};\n    t.base = runtime::BaseKind::{};\n    t.link_count = link_count;\n",
                   robot.geometry == Geometry::planar ? "true" : "false", base);
  if (robot.is_tree()) s += "    t.link_parents = link_parents;\n";
  if (!robot.end_effectors.empty())
    s += "    t.end_effector_count = end_effector_count;\n    t.end_effector_names = end_effector_names;\n"
         "    t.end_effector_links = end_effector_links;\n";
  if (k.free_floating) s += "    t.base_twist_dim = base_twist_dim;\n";
  if (k.flexible) s += fmt::format("    t.motor_count = {};\n", robot.links.size());
  if (!robot.symbol_order.empty())
    s += "    t.parameter_count = parameter_count;\n    t.parameter_names = parameter_names;\n"
         "    t.parameter_defaults = parameter_defaults;\n";
  s += fill;
  if (pairs > 0)
    s += fmt::format("    static runtime::RecoveryKernels recovery[{}];\n", pairs) + recovery +
         fmt::format("    t.recovery_count = {};\n    t.recovery = recovery;\n", pairs);
  s += "    return t;\n  }();\n  return table;\n}\n\n}  // namespace recoverdyn::generated::" + ns + "\n";
  return s;
}

}  // namespace recoverdyn::codegen
