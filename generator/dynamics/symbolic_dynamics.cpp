#include "generator/dynamics/symbolic_dynamics.hpp"

#include "generator/dynamics/gravity.hpp"

namespace recoverdyn {

using namespace GiNaC;

namespace {
matrix m_(const ex& e) { return ex_to<matrix>(e.evalm()); }

ex quadratic_form(const matrix& H, const std::vector<Coordinate>& coordinates) {
  const unsigned n = H.rows();
  ex t = 0;
  for (unsigned i = 0; i < n; ++i) {
    t += H(i, i) * coordinates[i].qd * coordinates[i].qd / 2;
    for (unsigned j = i + 1; j < n; ++j) t += H(i, j) * coordinates[i].qd * coordinates[j].qd;
  }
  return t;
}

bool base_actuated(const RobotDescription& robot, const std::string& name) {
  auto it = robot.base.actuated.find(name);
  return it != robot.base.actuated.end() && it->second;
}
// Paper 2 eqs. (16a), (16b), (19c): V_el = 1/2 (theta_m - q)^T K (theta_m - q),
// D = 1/2 (theta_m_dot - q_dot)^T B (theta_m_dot - q_dot), generalized force n tau on the motors.
void add_joint_flexibility(SymbolicDynamics& d, const RobotDescription& robot) {
  const std::size_t total = d.coordinates.size();
  const std::size_t n_links = robot.links.size();
  const std::size_t first_joint = total - 2 * n_links;  // after any base coordinates
  d.elastic_potential = 0;
  d.dissipation = 0;
  matrix spring(static_cast<unsigned>(total), 1), damping(static_cast<unsigned>(total), 1);
  matrix input(static_cast<unsigned>(total), static_cast<unsigned>(n_links));
  for (std::size_t k = 0; k < n_links; ++k) {
    const MotorDescription& m = *robot.links[k].motor;
    const Coordinate& q = d.coordinates[first_joint + k];
    const Coordinate& theta = d.coordinates[first_joint + n_links + k];
    ex deflection = theta.q - q.q, rate = theta.qd - q.qd;
    d.elastic_potential += m.stiffness.expr * deflection * deflection / 2;
    d.dissipation += m.damping.expr * rate * rate / 2;
    unsigned link_row = static_cast<unsigned>(first_joint + k), motor_row = static_cast<unsigned>(first_joint + n_links + k);
    spring(link_row, 0) = -m.stiffness.expr * deflection;
    spring(motor_row, 0) = m.stiffness.expr * deflection;
    damping(link_row, 0) = -m.damping.expr * rate;
    damping(motor_row, 0) = m.damping.expr * rate;
    input(motor_row, static_cast<unsigned>(k)) = m.gear_ratio.expr;
  }
  d.spring_force = spring;
  d.damping_force = damping;
  d.motor_input = input;
  d.potential_energy += d.elastic_potential;
}

}  // namespace

std::vector<symbol> SymbolicDynamics::parameter_symbols() const {
  std::vector<symbol> out;
  for (const auto& name : robot->symbol_order) out.push_back(robot->symbols.at(name));
  return out;
}

SymbolicDynamics derive_dynamics(const RobotDescription& robot, const DerivationOptions& options) {
  SymbolicDynamics d;
  d.robot = &robot;
  d.christoffel_terms = options.christoffel;
  // C and C qd from the Christoffel symbols of H (or zero, to be differentiated numerically);
  // the Euler-Poincare terms of a quasi-velocity base are added to both and kept apart.
  auto derive_velocity_terms = [&d, &options] {
    const unsigned dim = d.inertia.rows();
    if (options.christoffel) {
      d.velocity = velocity_terms(d.inertia, d.coordinates);
    } else {
      d.velocity.coriolis = matrix(dim, dim);
      d.velocity.bias = matrix(dim, 1);
    }
    d.euler_poincare_bias = matrix(dim, 1);
  };
  auto add_euler_poincare_bias = [&d](unsigned row, const ex& e) {
    d.velocity.bias(row, 0) += e;
    d.euler_poincare_bias(row, 0) += e;
  };
  d.kinematics = build_kinematics(robot);
  const KinematicModel& kin = d.kinematics;
  const bool planar = robot.geometry == Geometry::planar;
  const std::vector<Coordinate> chain = kin.coordinates();  // joints, then motors
  const unsigned n = static_cast<unsigned>(chain.size());
  d.end_effector = kin.end_effector;

  switch (robot.base.mode) {
    case BaseMode::fixed: {
      d.coordinates = chain;
      d.full_blocks = mass_matrix_blocks(kin, false);
      d.inertia = d.full_blocks.full;
      derive_velocity_terms();
      break;
    }
    case BaseMode::free_floating: {
      d.coordinates = chain;
      d.full_blocks = mass_matrix_blocks(kin, true);
      d.free_floating = reduce_free_floating(d.full_blocks, kin.total_mass);
      d.inertia = d.free_floating->reduced_inertia;
      derive_velocity_terms();
      break;
    }
    case BaseMode::attitude_controlled: {
      d.full_blocks = mass_matrix_blocks(kin, true);
      d.attitude_controlled = eliminate_linear_momentum(d.full_blocks, kin.total_mass);
      d.inertia = d.attitude_controlled->inertia;
      std::vector<Coordinate> base;
      if (planar) {
        // The body-frame metric does not depend on theta0: theta0 is an ordinary coordinate here.
        base.push_back(make_coordinate("theta0", CoordinateKind::base_angular, true, true));
      } else {
        for (const char* name : {"rx0", "ry0", "rz0"}) {
          base.push_back(make_coordinate(name, CoordinateKind::base_angular, true, true));
          base.back().quasi = true;
        }
        d.quasi_velocity_base = true;
      }
      d.coordinates = base;
      d.coordinates.insert(d.coordinates.end(), chain.begin(), chain.end());
      derive_velocity_terms();
      if (!planar) {
        // Euler-Poincare term of the rotation group: torque rows gain w x p_w (p = H nu).
        const unsigned dim = 3 + n;
        matrix nu(dim, 1);
        for (unsigned i = 0; i < dim; ++i) nu(i, 0) = d.coordinates[i].qd;
        matrix p = m_(d.inertia.mul(nu));
        matrix spw = skew(matrix{{p(0, 0)}, {p(1, 0)}, {p(2, 0)}});
        for (unsigned r = 0; r < 3; ++r) {
          ex torque = 0;
          for (unsigned c = 0; c < 3; ++c) {
            d.velocity.coriolis(r, c) += -spw(r, c);
            torque += -spw(r, c) * nu(c, 0);
          }
          add_euler_poincare_bias(r, torque);
        }
      }
      break;
    }
    case BaseMode::floating: {
      d.full_blocks = mass_matrix_blocks(kin, true);
      if (planar) {
        // World-frame base coordinates (x0, y0, theta0): v_body = R(theta0)^T v_world.
        std::vector<Coordinate> base = {
            make_coordinate("x0", CoordinateKind::base_linear, true, base_actuated(robot, "x0")),
            make_coordinate("y0", CoordinateKind::base_linear, true, base_actuated(robot, "y0")),
            make_coordinate("theta0", CoordinateKind::base_angular, true, base_actuated(robot, "theta0"))};
        const unsigned dim = 3 + n;
        matrix T(dim, dim);
        ex c0 = base[2].c, s0 = base[2].s;
        T(0, 0) = c0;
        T(0, 1) = s0;
        T(1, 0) = -s0;
        T(1, 1) = c0;
        for (unsigned i = 2; i < dim; ++i) T(i, i) = 1;
        matrix Hw = m_(T.transpose().mul(d.full_blocks.full).mul(T));
        d.inertia = Hw;
        d.coordinates = base;
        d.coordinates.insert(d.coordinates.end(), chain.begin(), chain.end());
        derive_velocity_terms();
      } else {
        // Base twist in the base frame as quasi-velocities: H does not depend on the base pose,
        // and the base rows gain the Euler-Poincare terms
        //   force:  w x p_v          torque: w x p_w + v x p_v     (p = H nu).
        std::vector<Coordinate> base;
        for (const char* name : {"x0", "y0", "z0"}) {
          base.push_back(make_coordinate(name, CoordinateKind::base_linear, true, base_actuated(robot, name)));
          base.back().quasi = true;
        }
        for (const char* name : {"rx0", "ry0", "rz0"}) {
          base.push_back(make_coordinate(name, CoordinateKind::base_angular, true, base_actuated(robot, name)));
          base.back().quasi = true;
        }
        d.quasi_velocity_base = true;
        d.inertia = d.full_blocks.full;
        d.coordinates = base;
        d.coordinates.insert(d.coordinates.end(), chain.begin(), chain.end());
        derive_velocity_terms();
        const unsigned dim = 6 + n;
        matrix nu(dim, 1);
        for (unsigned i = 0; i < dim; ++i) nu(i, 0) = d.coordinates[i].qd;
        matrix p = m_(d.inertia.mul(nu));
        matrix pv = matrix{{p(0, 0)}, {p(1, 0)}, {p(2, 0)}}, pw = matrix{{p(3, 0)}, {p(4, 0)}, {p(5, 0)}};
        matrix spv = skew(pv), spw = skew(pw);
        // C_ad (skew-symmetric): rows 0-2: -[p_v]x on w; rows 3-5: -[p_v]x on v, -[p_w]x on w.
        for (unsigned r = 0; r < 3; ++r)
          for (unsigned c = 0; c < 3; ++c) {
            d.velocity.coriolis(r, 3 + c) += -spv(r, c);
            d.velocity.coriolis(3 + r, c) += -spv(r, c);
            d.velocity.coriolis(3 + r, 3 + c) += -spw(r, c);
          }
        for (unsigned r = 0; r < 3; ++r) {
          ex force = 0, torque = 0;
          for (unsigned c = 0; c < 3; ++c) {
            force += -spv(r, c) * nu(3 + c, 0);
            torque += -spv(r, c) * nu(c, 0) - spw(r, c) * nu(3 + c, 0);
          }
          add_euler_poincare_bias(r, force);
          add_euler_poincare_bias(3 + r, torque);
        }
      }
      break;
    }
  }
  d.kinetic_energy = quadratic_form(d.inertia, d.coordinates);
  if (robot.flexible()) add_joint_flexibility(d, robot);
  if (robot.gravity) {
    GravityTerms g = gravity_terms(kin, robot, d.coordinates);
    d.gravity = g.generalized_gravity;
    d.potential_energy += g.potential_energy;
  }
  return d;
}

std::vector<int> inertia_tree(const SymbolicDynamics& d) {
  const KinematicModel& kin = d.kinematics;
  const BaseMode mode = d.robot ? d.robot->base.mode : kin.base_mode;
  if (!kin.is_tree() || !kin.motors.empty() || mode == BaseMode::free_floating || mode == BaseMode::attitude_controlled)
    return {};
  std::vector<int> row_of_link(kin.joints.size(), -1), lambda(d.dof(), -1);
  int last_base_row = -1;
  for (std::size_t i = 0; i < d.dof(); ++i) {
    for (std::size_t k = 0; k < kin.joints.size(); ++k)
      if (d.coordinates[i].name == kin.joints[k].name) row_of_link[k] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < d.dof(); ++i) {
    bool joint = false;
    for (std::size_t k = 0; k < kin.joints.size(); ++k) {
      if (row_of_link[k] != static_cast<int>(i)) continue;
      joint = true;
      lambda[i] = kin.parents[k] < 0 ? last_base_row : row_of_link[static_cast<std::size_t>(kin.parents[k])];
    }
    if (!joint) {
      lambda[i] = last_base_row;  // base rows come first, one after the other
      last_base_row = static_cast<int>(i);
    }
  }
  return lambda;
}

}  // namespace recoverdyn
