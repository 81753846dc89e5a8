#include "generator/dynamics/gravity.hpp"

namespace recoverdyn {

using namespace GiNaC;

GravityTerms gravity_terms(const KinematicModel& model, const RobotDescription& robot,
                           const std::vector<Coordinate>& coordinates) {
  GravityTerms out;
  out.potential_energy = 0;
  const auto& g = *robot.gravity;
  std::vector<const BodyKinematics*> bodies;
  for (std::size_t k = 1; k < model.bodies.size(); ++k) bodies.push_back(&model.bodies[k]);
  for (const auto& rotor : model.rotors) bodies.push_back(&rotor);
  for (const BodyKinematics* body : bodies) {
    const BodyKinematics& b = *body;
    ex dot = g[0].expr * b.com(0, 0) + g[1].expr * b.com(1, 0) + g[2].expr * b.com(2, 0);
    out.potential_energy += -b.mass * dot;
  }
  out.generalized_gravity = matrix(static_cast<unsigned>(coordinates.size()), 1);
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    out.generalized_gravity(static_cast<unsigned>(i), 0) = derivative_along(out.potential_energy, coordinates[i]);
  return out;
}

}  // namespace recoverdyn
