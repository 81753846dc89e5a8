#include "tests/flexible_runtime/symbolic_kernels.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace recoverdyn::testing {

namespace {

using namespace GiNaC;

struct Slot {
  std::unique_ptr<RobotDescription> robot;
  std::unique_ptr<SymbolicDynamics> dynamics;
  std::unique_ptr<DynamicsEvaluator> evaluator;
  std::unique_ptr<ExpressionTape> extras;  // potential, base CM offset, full H, link origins
  std::vector<std::string> names;
  std::vector<const char*> name_pointers;
  std::vector<double> parameters;
  int n = 0, full_dim = 0, links = 0, motors = 0;
  runtime::KernelTable table;

  NumericDynamics at(const double* q, const double* qd) const {
    std::vector<double> qv(q, q + n), qdv = qd ? std::vector<double>(qd, qd + n) : std::vector<double>(n, 0.0);
    return evaluator->evaluate(qv, qdv);
  }
  std::vector<double> extra(const double* q) const {
    std::vector<double> in;
    for (int i = 0; i < n; ++i) {
      if (dynamics->coordinates[i].trigonometric()) {
        in.push_back(std::cos(q[i]));
        in.push_back(std::sin(q[i]));
      }
      in.push_back(q[i]);
    }
    in.insert(in.end(), parameters.begin(), parameters.end());
    return extras->evaluate(in);
  }
};

Slot slots[2];

template <int S>
struct Kernels {
  static Slot& s() { return slots[S]; }
  static void mass_matrix(const double* q, double* H, const double* /*p*/) {
    NumericDynamics d = s().at(q, nullptr);
    for (int i = 0; i < s().n; ++i)
      for (int j = 0; j < s().n; ++j) H[i * s().n + j] = d.H[i][j];
  }
  static void bias(const double* q, const double* qd, double* b, const double* /*p*/) {
    NumericDynamics d = s().at(q, qd);
    for (int i = 0; i < s().n; ++i) b[i] = d.bias[i];
  }
  static double potential(const double* q, const double* /*p*/) { return s().extra(q)[0]; }
  static void base_cm(const double* q, double* r, const double* /*p*/) {
    std::vector<double> e = s().extra(q);
    for (int i = 0; i < 3; ++i) r[i] = e[1 + i];
  }
  static void full_mass(const double* q, double* H, const double* /*p*/) {
    std::vector<double> e = s().extra(q);
    for (int i = 0; i < s().full_dim * s().full_dim; ++i) H[i] = e[4 + i];
  }
  static void link_origins(const double* q, double* p, const double* /*p*/) {
    std::vector<double> e = s().extra(q);
    for (int i = 0; i < 3 * s().links; ++i) p[i] = e[4 + s().full_dim * s().full_dim + i];
  }
  static void end_effector(const double* q, double* x, const double* /*p*/) {
    NumericDynamics d = s().at(q, nullptr);
    for (int i = 0; i < 3; ++i) x[i] = d.end_effector[i];
  }
  static void base_velocity(const double* q, const double* qd, double* w, double* v, const double* /*p*/) {
    NumericDynamics d = s().at(q, qd);
    for (std::size_t i = 0; i < d.base_angular_velocity->size(); ++i) w[i] = (*d.base_angular_velocity)[i];
    for (std::size_t i = 0; i < d.base_linear_velocity->size(); ++i) v[i] = (*d.base_linear_velocity)[i];
  }
  static void spring(const double* q, double* f, const double* /*p*/) {
    NumericDynamics d = s().at(q, nullptr);
    for (int i = 0; i < s().n; ++i) f[i] = (*d.spring_force)[i];
  }
  static void damping(const double* qd, double* f, const double* /*p*/) {
    std::vector<double> zero(s().n, 0.0);
    NumericDynamics d = s().at(zero.data(), qd);
    for (int i = 0; i < s().n; ++i) f[i] = (*d.damping_force)[i];
  }
  static void motor_input(double* N, const double* /*p*/) {
    const matrix& input = *s().dynamics->motor_input;
    for (unsigned i = 0; i < input.rows(); ++i)
      for (unsigned j = 0; j < input.cols(); ++j) {
        ex v = input(i, j);
        for (std::size_t k = 0; k < s().robot->symbol_order.size(); ++k)
          v = v.subs(s().robot->symbols.at(s().robot->symbol_order[k]) == numeric(s().parameters[k]));
        N[i * input.cols() + j] = ex_to<numeric>(evalf(v)).to_double();
      }
  }
};

template <int S>
const runtime::KernelTable& load(const std::string& file) {
  Slot& s = slots[S];
  if (s.robot) return s.table;
  s.robot = std::make_unique<RobotDescription>(read_robot_description(file));
  s.dynamics = std::make_unique<SymbolicDynamics>(derive_dynamics(*s.robot));
  s.evaluator = std::make_unique<DynamicsEvaluator>(*s.dynamics);
  const SymbolicDynamics& d = *s.dynamics;
  s.n = static_cast<int>(d.dof());
  s.links = static_cast<int>(d.kinematics.bodies.size()) - 1;
  for (const auto& name : s.robot->symbol_order)
    s.parameters.push_back(ex_to<numeric>(s.robot->symbol_defaults.at(name).evalf()).to_double());
  std::vector<symbol> inputs;
  for (const auto& c : d.coordinates) {
    if (c.trigonometric()) {
      inputs.push_back(c.c);
      inputs.push_back(c.s);
    }
    inputs.push_back(c.q);
  }
  for (const auto& name : s.robot->symbol_order) inputs.push_back(s.robot->symbols.at(name));
  std::vector<ex> outputs{d.potential_energy};
  ex moment[3] = {0, 0, 0};
  for (std::size_t b = 1; b < d.kinematics.bodies.size(); ++b)
    for (int i = 0; i < 3; ++i) moment[i] += d.kinematics.bodies[b].mass * d.kinematics.bodies[b].com(i, 0);
  for (const auto& rotor : d.kinematics.rotors)
    for (int i = 0; i < 3; ++i) moment[i] += rotor.mass * rotor.com(i, 0);
  for (int i = 0; i < 3; ++i) outputs.push_back(-moment[i] / d.kinematics.total_mass);
  const bool moving = d.free_floating.has_value();
  s.full_dim = moving ? static_cast<int>(d.full_blocks.full.rows()) : 0;
  for (int i = 0; i < s.full_dim; ++i)
    for (int j = 0; j < s.full_dim; ++j) outputs.push_back(d.full_blocks.full(i, j));
  for (int b = 0; b < s.links; ++b)
    for (int i = 0; i < 3; ++i) outputs.push_back(d.kinematics.bodies[b + 1].origin(i, 0));
  s.extras = std::make_unique<ExpressionTape>(inputs, outputs);
  for (const auto& c : d.coordinates) s.names.push_back(c.name);
  for (const auto& name : s.names) s.name_pointers.push_back(name.c_str());
  runtime::KernelTable& t = s.table;
  t.name = s.robot->name.c_str();
  t.dof = s.n;
  t.coordinate_names = s.name_pointers.data();
  t.planar = s.robot->geometry == Geometry::planar;
  t.link_count = s.links;
  switch (s.robot->base.mode) {
    case BaseMode::fixed: t.base = runtime::BaseKind::fixed; break;
    case BaseMode::floating: t.base = runtime::BaseKind::floating; break;
    case BaseMode::free_floating: t.base = runtime::BaseKind::free_floating; break;
    case BaseMode::attitude_controlled: t.base = runtime::BaseKind::attitude_controlled; break;
  }
  using K = Kernels<S>;
  t.mass_matrix = &K::mass_matrix;
  t.bias = &K::bias;
  t.end_effector = &K::end_effector;
  t.link_origins = &K::link_origins;
  t.potential_energy = &K::potential;
  if (moving) {
    t.base_velocity = &K::base_velocity;
    t.base_twist_dim = d.full_blocks.linear_dim + d.full_blocks.angular_dim;
    t.full_mass_matrix = &K::full_mass;
  }
  if (moving || s.robot->base.mode == BaseMode::attitude_controlled) t.base_cm_from_system_cm = &K::base_cm;
  if (d.spring_force) {
    t.motor_count = static_cast<int>(d.motor_input->cols());
    t.spring_force = &K::spring;
    t.damping_force = &K::damping;
    t.motor_input = &K::motor_input;
  }
  return t;
}

}  // namespace

const runtime::KernelTable& symbolic_kernel_table(const std::string& robot_file, int slot) {
  if (slot == 0) return load<0>(robot_file);
  if (slot == 1) return load<1>(robot_file);
  throw std::invalid_argument("symbolic_kernel_table: slot 0 or 1");
}

}  // namespace recoverdyn::testing
