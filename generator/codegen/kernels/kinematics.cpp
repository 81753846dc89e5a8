// Positions from the kinematic model, in the base frame (fixed base: the world frame): the end
// effector, its Jacobian with the base at rest, the link-frame origins and, for a moving base,
// the base CM relative to the system CM; for the description's named end effectors (a tree's
// arms, fingers) their positions and stacked Jacobians.
#include "generator/codegen/kernels/families.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

ex jacobian_entry(const KernelContext& c, const matrix& J, int row, int coordinate) {
  // J has a column per joint (and motor); base coordinates, which come first, have none.
  const int column = coordinate - (c.n - static_cast<int>(c.d.kinematics.coordinates().size()));
  return column >= 0 && column < static_cast<int>(J.cols()) ? J(row, column) : ex(0);
}

std::string end_effector_list(const KinematicModel& kin) {
  std::string names;
  for (std::size_t e = 0; e < kin.end_effectors.size(); ++e) names += (e ? ", " : "") + kin.end_effectors[e].name;
  return names;
}

namespace {

// The description's named end effectors (several arms, fingers): positions, one row each, and
// their linear Jacobians stacked, each as end_effector / end_effector_jacobian compute the first.
void build_end_effector_kernels(KernelContext& c) {
  const KinematicModel& kin = c.d.kinematics;
  const int n = c.n;
  const std::string names = end_effector_list(kin);
  std::vector<ProgramOutput> outs;
  for (std::size_t e = 0; e < kin.end_effectors.size(); ++e)
    for (int i = 0; i < 3; ++i)
      outs.push_back({kin.end_effectors[e].position(i, 0), {fmt::format("x[{}]", 3 * e + i)}, 0});
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("end_effectors", "Positions of the named end effectors in the base frame" +
                                  std::string(c.result.free_floating ? " (origin at the base CM)" : "") +
                                  ", one row each (E x 3): " + names + "."),
      false, outs));
  outs.clear();
  for (std::size_t e = 0; e < kin.end_effectors.size(); ++e)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < n; ++j)
        outs.push_back({jacobian_entry(c, kin.end_effectors[e].jacobian, i, j),
                        {fmt::format("J[{}]", (3 * static_cast<int>(e) + i) * n + j)}, 0});
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("end_effectors_jacobian", "Linear Jacobians of the named end effectors, base frame, base at rest, "
                                       "stacked (3 E x dof, rows 3e..3e+2): " + names + "."),
      false, outs));
}

}  // namespace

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
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < n; ++j) outs.push_back({jacobian_entry(c, J, i, j), {fmt::format("J[{}]", i * n + j)}, 0});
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
  if (!kin.end_effectors.empty()) build_end_effector_kernels(c);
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
