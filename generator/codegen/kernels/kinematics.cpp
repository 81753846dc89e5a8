// Positions from the kinematic model, in the base frame (fixed base: the world frame): the end
// effector, its Jacobian with the base at rest, the link-frame origins and, for a moving base,
// the base CM relative to the system CM.
#include "generator/codegen/kernels/families.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

void build_kinematic_kernels(KernelContext& c) {
  const KinematicModel& kin = c.d.kinematics;
  const int n = c.n;
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < 3; ++i) outs.push_back({c.d.end_effector(i, 0), {fmt::format("x[{}]", i)}, 0});
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("end_effector", std::string("End-effector position in the base frame") +
                                 (c.result.free_floating ? " (origin at the base CM)." : " (fixed base: world).")),
      false, outs));
  outs.clear();
  const matrix& J = kin.end_effector_jacobian;
  const int joint_columns = static_cast<int>(J.cols());
  const int first_joint = n - static_cast<int>(kin.coordinates().size());  // base coordinates come first
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) {
      const int jc = j - first_joint;
      ex e = jc >= 0 && jc < joint_columns ? J(i, jc) : ex(0);
      outs.push_back({e, {fmt::format("J[{}]", i * n + j)}, 0});
    }
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("end_effector_jacobian", "Linear Jacobian of the end effector, base frame, base at rest (3 x dof)."), false,
      outs));
  outs.clear();
  const int links = static_cast<int>(kin.bodies.size()) - 1;
  for (int b = 0; b < links; ++b)
    for (int i = 0; i < 3; ++i)
      outs.push_back({kin.bodies[b + 1].origin(i, 0), {fmt::format("origins[{}]", 3 * b + i)}, 0});
  c.result.kernels.push_back(
      c.tape_kernel(c.spec("link_origins", "Origins of the link frames in the base frame (link_count x 3)."), false, outs));
}

KernelSpec base_cm_kernel(const KernelContext& c) {
  const KinematicModel& kin = c.d.kinematics;
  ex mass_moment[3] = {0, 0, 0};
  for (std::size_t b = 1; b < kin.bodies.size(); ++b)
    for (int i = 0; i < 3; ++i) mass_moment[i] += kin.bodies[b].mass * kin.bodies[b].com(i, 0);
  for (const auto& rotor : kin.rotors)
    for (int i = 0; i < 3; ++i) mass_moment[i] += rotor.mass * rotor.com(i, 0);
  std::vector<ProgramOutput> outs;
  for (int i = 0; i < 3; ++i) outs.push_back({-mass_moment[i] / kin.total_mass, {fmt::format("r[{}]", i)}, 0});
  return c.tape_kernel(
      c.spec("base_cm_from_system_cm",
             "Base CM relative to the system CM, base frame: -(sum_k m_k com_k) / M (the base CM is the base-frame "
             "origin)."),
      false, outs);
}

}  // namespace recoverdyn::codegen
