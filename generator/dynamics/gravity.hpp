// Gravity for arms on the ground (orbiting systems have none): V = -sum_k m_k g . p_k and
// the generalized gravity vector g(q) = dV/dq.
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/model/kinematic_model.hpp"

namespace recoverdyn {

struct GravityTerms {
  GiNaC::ex potential_energy;
  GiNaC::matrix generalized_gravity;  // n x 1
};

GravityTerms gravity_terms(const KinematicModel& model, const RobotDescription& robot,
                           const std::vector<Coordinate>& coordinates);

}  // namespace recoverdyn
