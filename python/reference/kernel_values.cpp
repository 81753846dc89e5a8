// The tests' C++ side of "Python equals the C++ kernel bit for bit": reads, on stdin,
//   robot NAME
//   set PARAMETER VALUE            (any number of lines)
//   kernel KERNEL ROWS
//   ROWS lines of 3 dof values     (q, qd, and qdd or tau), C99 hex floats
// and prints one line per row with the kernel's outputs through runtime::RobotModel (hex
// floats, row-major, the outputs in the order of the Python method's result).
#include "generated/registry.hpp"
#include "runtime/model/robot_model.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace recoverdyn::runtime;

namespace {

template <class Derived>
void emit(const Eigen::DenseBase<Derived>& m, std::vector<double>& out) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(m(i, j));
}

std::vector<double> evaluate(const RobotModel& m, const std::string& kernel, const Vector& q, const Vector& qd,
                             const Vector& x) {
  std::vector<double> out;
  if (kernel == "mass_matrix") emit(m.mass_matrix(q), out);
  else if (kernel == "bias") emit(m.bias(q, qd), out);
  else if (kernel == "gravity") emit(m.gravity(q), out);
  else if (kernel == "nonlinear_effects") emit(m.nonlinear_effects(q, qd), out);
  else if (kernel == "inverse_dynamics") emit(m.inverse_dynamics_derivatives(q, qd, x).tau, out);
  else if (kernel == "forward_dynamics") emit(*m.forward_dynamics(q, qd, x), out);
  else if (kernel == "spring_force") emit(m.spring_force(q), out);
  else if (kernel == "damping_force") emit(m.damping_force(qd), out);
  else if (kernel == "kinetic_energy") out.push_back(m.kinetic_energy(q, qd));
  else if (kernel == "potential_energy") out.push_back(m.potential_energy(q));
  else if (kernel == "base_velocity") {
    const BaseVelocity v = m.base_velocity(q, qd);
    emit(v.angular, out);
    emit(v.linear, out);
  } else if (kernel == "end_effector") emit(m.end_effector(q), out);
  else if (kernel == "link_origins") emit(m.link_origins(q), out);
  else if (kernel == "end_effectors") emit(m.end_effectors(q), out);
  else if (kernel == "end_effectors_jacobian") emit(m.end_effectors_jacobian(q), out);
  else if (kernel == "generalized_jacobian") emit(m.generalized_jacobian(q), out);
  else if (kernel == "end_effectors_generalized_jacobian") emit(m.end_effectors_generalized_jacobian(q), out);
  else if (kernel == "jacobian") {
    Matrix J(3, m.dof());
    m.table().end_effector_jacobian(q.data(), J.data(), m.parameter_values().empty() ? nullptr : m.parameter_values().data());
    emit(J, out);
  } else if (kernel == "inverse_dynamics_derivatives") {
    const InverseDynamicsDerivatives d = m.inverse_dynamics_derivatives(q, qd, x);
    emit(d.tau, out);
    emit(d.dtau_dq, out);
    emit(d.dtau_dqd, out);
  } else if (kernel == "forward_dynamics_derivatives") {
    const ForwardDynamicsDerivatives d = *m.forward_dynamics_derivatives(q, qd, x);
    emit(d.qdd, out);
    emit(d.dqdd_dq, out);
    emit(d.dqdd_dqd, out);
    emit(d.dqdd_dtau, out);
  } else {
    std::cerr << "kernel_values: unknown kernel " << kernel << "\n";
    std::exit(2);
  }
  return out;
}

}  // namespace

int main() {
  std::string word, name, kernel;
  std::cin >> word >> name;
  const KernelTable* table = recoverdyn::generated::builtin_registry().find(name);
  if (word != "robot" || !table) {
    std::cerr << "kernel_values: no built-in robot '" << name << "'\n";
    return 2;
  }
  RobotModel model(*table);
  long rows = 0;
  while (std::cin >> word) {
    if (word == "set") {
      std::string parameter, value;
      std::cin >> parameter >> value;
      model.set_parameter(parameter, std::strtod(value.c_str(), nullptr));
    } else if (word == "kernel") {
      std::cin >> kernel >> rows;
      break;
    }
  }
  const int n = model.dof();
  Vector q(n), qd(n), x(n);
  for (long r = 0; r < rows; ++r) {
    for (Vector* v : {&q, &qd, &x})
      for (int i = 0; i < n; ++i) {
        std::cin >> word;
        (*v)[i] = std::strtod(word.c_str(), nullptr);
      }
    const std::vector<double> out = evaluate(model, kernel, q, qd, x);
    for (std::size_t k = 0; k < out.size(); ++k) std::printf(k ? " %a" : "%a", out[k]);
    std::printf("\n");
  }
  return 0;
}
