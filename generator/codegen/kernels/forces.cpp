// Generalized forces besides inertia: gravity g(q) = dV/dq and the potential energy, and for
// flexible joints (paper 2) the spring and damper forces of eqs. (16a), (16b) and the motor
// input matrix of eq. (19c), and dg/dq. Built first: the dynamics kernels call them.
#include "generator/codegen/kernels/families.hpp"
#include "generator/symbolic/coordinates.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

namespace {

void flexible_joint_forces(KernelContext& c) {
  std::vector<ProgramOutput> outs;
  KernelContext::vector_outputs(outs, KernelContext::entries(*c.d.spring_force), "f");
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("spring_force",
             "Joint-spring forces dV_el/dq, V_el = 1/2 (theta_m - q)^T K (theta_m - q) (paper 2 eq. 16a)."),
      false, outs));
  outs.clear();
  KernelContext::vector_outputs(outs, KernelContext::entries(*c.d.damping_force), "f");
  StraightLineProgram program(c.rate_and_parameter_inputs(), outs);
  KernelSpec k = c.spec("damping_force",
                        "Joint-damper forces dD/dqd, D = 1/2 (theta_m_dot - qd)^T B (theta_m_dot - qd) (paper 2 eq. 16b).");
  k.count = program.count();
  k.body = program.emit(0);
  c.result.kernels.push_back(k);
  const matrix& input = *c.d.motor_input;
  outs.clear();
  for (unsigned i = 0; i < input.rows(); ++i)
    for (unsigned j = 0; j < input.cols(); ++j)
      outs.push_back({input(i, j), {fmt::format("N[{}]", i * input.cols() + j)}, 0});
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("motor_input", "Generalized force per motor torque (paper 2 eq. 19c): Q = N tau_motor."), false, outs));
}

}  // namespace

void build_forces(KernelContext& c) {
  if (c.has_gravity) {
    std::vector<ProgramOutput> outs;
    KernelContext::vector_outputs(outs, KernelContext::entries(*c.d.gravity), "g");
    c.result.kernels.push_back(c.tape_kernel(c.spec("gravity", "Gravity vector g(q) = dV/dq."), false, outs));
    // dg/dq = d^2 V/dq^2 is symmetric: the upper triangle, mirrored.
    matrix dg(c.n, c.n);
    for (int k = 0; k < c.n; ++k) {
      CoordinateDifferentiator along(c.d.coordinates[k]);
      for (int i = 0; i <= k; ++i) dg(i, k) = dg(k, i) = along((*c.d.gravity)(i, 0));
    }
    outs.clear();
    KernelContext::symmetric_outputs(outs, dg, "dg_dq");
    c.result.kernels.push_back(c.tape_kernel(
        c.spec("gravity_derivative", "dg/dq = d^2 V/dq^2 (symmetric), the gravity part of dtau/dq."), false, outs));
  }
  if (c.has_gravity || c.d.spring_force) {
    std::vector<ProgramOutput> outs{{c.d.potential_energy, {"energy"}, 0}};
    KernelSpec k = c.tape_kernel(
        c.spec("potential_energy", "Potential energy V(q) (gravity and joint springs, paper 2 eq. 16a)."), false, outs,
        "  return energy;\n");
    k.body = "  double energy = 0.0;\n" + k.body;
    c.result.kernels.push_back(k);
  }
  if (c.d.spring_force) flexible_joint_forces(c);
}

}  // namespace recoverdyn::codegen
