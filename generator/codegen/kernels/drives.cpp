// tau_j = RNEA_j (gravity included, the environment's wrench on each loaded link subtracted from
// that link's force balance) + IA_j qdd_j + FV_j qd_j + FS_j sign(qd_j). The rigid-body kernels
// (and so the KernelTable) keep tau = H qdd + C qd + g, the model of the exact analysis.
#include "generator/codegen/kernels/drives.hpp"

#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

namespace recoverdyn::codegen {

using namespace GiNaC;

void drive_inverse_dynamics(KernelContext& c, const std::vector<ex>& base_acceleration,
                            const std::vector<ProgramInput>& accelerations, const std::vector<ex>& qdd) {
  const auto& links = c.d.robot->links;
  bool drives = false;
  for (const auto& link : links)
    drives = drives || link.rotor_inertia || link.viscous_friction || link.coulomb_friction || link.external_wrench;
  if (!drives) return;
  std::vector<std::vector<ex>> wrenches(links.size());
  for (std::size_t k = 0; k < links.size(); ++k)
    if (links[k].external_wrench)
      for (const Parameter& w : *links[k].external_wrench) wrenches[k].push_back(w.expr);
  SpatialRecursions rnea(c.d.kinematics);
  std::vector<ex> tau = rnea.newton_euler(c.rate_symbols(), qdd, base_acceleration, wrenches);
  std::vector<ProgramInput> inputs_extra = accelerations;
  for (int i = 0; i < c.n && i < static_cast<int>(links.size()); ++i) {
    const auto& link = links[static_cast<std::size_t>(i)];
    if (link.rotor_inertia) tau[i] += link.rotor_inertia->expr * qdd[i];
    if (link.viscous_friction) tau[i] += link.viscous_friction->expr * c.d.coordinates[i].qd;
    if (link.coulomb_friction) {
      // FS_j sign(qd_j) is an input of the straight-line program, selected (not multiplied) by the
      // kernel: FS_j, -FS_j or 0.
      const Parameter& fs = *link.coulomb_friction;
      const std::string value = fs.symbol ? "p." + identifier(*fs.symbol)
                                          : fmt::format("{:.17g}", ex_to<numeric>(fs.value.evalf()).to_double());
      symbol coulomb(fmt::format("coulomb{}", i));
      inputs_extra.push_back(
          {coulomb, fmt::format("(qd[{0}] > 0.0 ? {1} : (qd[{0}] < 0.0 ? -{1} : 0.0))", i, value), false});
      tau[i] += coulomb;
    }
  }
  std::vector<ProgramOutput> outs;
  KernelContext::vector_outputs(outs, tau, "tau");
  c.result.kernels.push_back(c.tape_kernel(
      c.spec("inverse_dynamics_with_drives",
             "Joint torques with the drive and load data (Khalil's customized Newton-Euler in link frames): "
             "tau = H qdd + C qd + g - J^T w_ext + IA qdd + FV qd + FS sign(qd), w_ext the environment's wrench on a "
             "link (link frame, force then moment)."),
      true, outs, "", rnea.bindings(), inputs_extra));
}

}  // namespace recoverdyn::codegen
