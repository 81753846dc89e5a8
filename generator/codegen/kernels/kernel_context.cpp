#include "generator/codegen/kernels/kernel_context.hpp"

#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace recoverdyn::codegen {

using namespace GiNaC;
using Kind = KernelArgument::Kind;

KernelArgument helper_in(const std::string& name, int rows, int cols) { return {Kind::input_array, name, rows, cols, ""}; }
KernelArgument helper_out(const std::string& name, int rows, int cols) {
  return {Kind::output_array, name, rows, cols, ""};
}
KernelArgument parameters_argument() { return {Kind::parameters, "p", 0, 0, ""}; }

KernelContext::KernelContext(const SymbolicDynamics& dynamics, const GenerateOptions& o)
    : d(dynamics), options(o), n(static_cast<int>(dynamics.dof())) {
  for (std::size_t k = 0; k < d.coordinates.size(); ++k) {
    const Coordinate& c = d.coordinates[k];
    if (c.trigonometric()) {
      trig_.push_back({c.c, "c_" + identifier(c.name), false});
      trig_.push_back({c.s, "s_" + identifier(c.name), false});
      trig_index_.push_back(static_cast<int>(k));
      trig_index_.push_back(static_cast<int>(k));
    }
    positions_.push_back({c.q, fmt::format("q[{}]", k), false});
    rates_.push_back({c.qd, fmt::format("qd[{}]", k), false});
  }
  for (const auto& name : d.robot->symbol_order)
    parameters_.push_back({d.robot->symbols.at(name), "p." + identifier(name), false});
  if (d.gravity)
    for (unsigned i = 0; i < d.gravity->rows(); ++i) has_gravity = has_gravity || !(*d.gravity)(i, 0).is_zero();
  result.has_gravity = has_gravity;
  result.flexible = d.spring_force.has_value();
  sizes.dof = n;
  sizes.link_count = static_cast<int>(d.kinematics.bodies.size()) - 1;
  if (d.robot->base.mode == BaseMode::free_floating) {
    const bool planar = d.kinematics.geometry == Geometry::planar;
    sizes.base_linear = planar ? 2 : 3;
    sizes.base_angular = planar ? 1 : 3;
  }
  if (d.motor_input) sizes.motors = static_cast<int>(d.motor_input->cols());
  sizes.end_effectors = static_cast<int>(d.kinematics.end_effectors.size());
}

KernelSpec KernelContext::spec(const std::string& name, const std::string& doc) const {
  KernelSpec k = catalogue_spec(name, sizes);
  k.doc = doc;
  return k;
}

KernelSpec KernelContext::pair_spec(const std::string& name, const FailurePair& pair, const std::string& doc) const {
  KernelSpec k = catalogue_spec(name, sizes, &pair);
  k.doc = doc;
  return k;
}

std::vector<ProgramInput> KernelContext::inputs(bool with_rates, const std::vector<ProgramInput>& extra) const {
  std::vector<ProgramInput> all = trig_;
  all.insert(all.end(), positions_.begin(), positions_.end());
  if (with_rates) all.insert(all.end(), rates_.begin(), rates_.end());
  all.insert(all.end(), parameters_.begin(), parameters_.end());
  all.insert(all.end(), extra.begin(), extra.end());
  return all;
}

std::vector<ProgramInput> KernelContext::rate_and_parameter_inputs() const {
  std::vector<ProgramInput> all = rates_;
  all.insert(all.end(), parameters_.begin(), parameters_.end());
  return all;
}

std::string KernelContext::trig_preamble(const std::vector<const StraightLineProgram*>& programs,
                                         OperationCount& count) const {
  std::string text;
  for (std::size_t t = 0; t < trig_.size(); ++t) {
    bool used = false;
    for (const auto* p : programs) used = used || p->uses(trig_[t].expression);
    if (!used) continue;
    const char* fn = t % 2 == 0 ? "std::cos" : "std::sin";
    text += fmt::format("  const double {} = {}(q[{}]);\n", trig_[t].expression, fn, trig_index_[t]);
    count.function_calls += 1;
  }
  return text;
}

KernelSpec KernelContext::tape_kernel(KernelSpec k, bool with_rates, const std::vector<ProgramOutput>& outs,
                                      const std::string& epilogue, const Bindings& bindings,
                                      const std::vector<ProgramInput>& extra) const {
  StraightLineProgram program(inputs(with_rates, extra), outs, "t", bindings);
  k.count = program.count();
  k.body = trig_preamble({&program}, k.count) + program.emit(0) + epilogue;
  return k;
}

void KernelContext::symmetric_outputs(std::vector<ProgramOutput>& outs, const matrix& M, const std::string& array,
                                      int phase, int offset) {
  const unsigned dim = M.rows();
  for (unsigned i = 0; i < dim; ++i)
    for (unsigned j = i; j < dim; ++j) {
      ProgramOutput o{M(i, j), {fmt::format("{}[{}]", array, offset + static_cast<int>(i * dim + j))}, phase};
      if (i != j) o.targets.push_back(fmt::format("{}[{}]", array, offset + static_cast<int>(j * dim + i)));
      outs.push_back(o);
    }
}

void KernelContext::vector_outputs(std::vector<ProgramOutput>& outs, const std::vector<ex>& v, const std::string& array,
                                   int phase) {
  for (std::size_t i = 0; i < v.size(); ++i) outs.push_back({v[i], {fmt::format("{}[{}]", array, i)}, phase});
}

std::vector<ex> KernelContext::entries(const matrix& M) {
  std::vector<ex> v;
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) v.push_back(M(i, j));
  return v;
}

std::string KernelContext::add_extra_forces(const std::string& h, OperationCount& count) const {
  if (!has_extra_forces()) return "";
  std::string text = "  double f[dof];\n";
  if (has_gravity) {
    text += fmt::format("  gravity(q, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
    count += find("gravity").count;
    count.additions += n;
  }
  if (d.spring_force) {
    text += fmt::format("  spring_force(q, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
    text += fmt::format("  damping_force(qd, f, p);\n  for (int i = 0; i < dof; ++i) {}[i] += f[i];\n", h);
    count += find("spring_force").count + find("damping_force").count;
    count.additions += 2 * n;
  }
  return text;
}

const KernelSpec& KernelContext::find(const std::string& name) const {
  for (const auto& k : result.kernels)
    if (k.name == name) return k;
  for (const auto& k : result.helpers)
    if (k.name == name) return k;
  throw std::logic_error("codegen: kernel " + name + " not built yet");
}

std::vector<ex> KernelContext::rate_symbols() const {
  std::vector<ex> r;
  for (const auto& c : d.coordinates) r.push_back(c.qd);
  return r;
}

void KernelContext::acceleration_symbols(std::vector<ProgramInput>& inputs, std::vector<ex>& qdd) const {
  for (int i = 0; i < n; ++i) {
    symbol a(fmt::format("qdd{}", i));
    inputs.push_back({a, fmt::format("qdd[{}]", i), false});
    qdd.push_back(a);
  }
}

std::vector<ex> KernelContext::base_twist_symbols(int base_dim, std::vector<ProgramInput>* inputs) const {
  std::vector<ex> nu;
  for (int r = 0; r < base_dim; ++r) {
    symbol s(fmt::format("nu_b{}", r));
    if (inputs) inputs->push_back({s, fmt::format("nu[{}]", r), true});
    nu.push_back(s);
  }
  return nu;
}

}  // namespace recoverdyn::codegen
