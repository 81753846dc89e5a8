// Spatial flexible-joint arms, checked against an independent
// computation: the kinetic energy of every body - links from the from-scratch Newton-Euler
// reference (tests/support), rotors added here from paper 2's assumptions (motor i on body i-1,
// CM on joint i's axis at the joint, angular velocity w_{i-1} + n_i theta_m_i_dot z_i, eq. 2;
// inertia I_m about the axis, I_transverse across it) - must equal 1/2 Theta_dot' H Theta_dot at
// random states, which determines the symmetric H completely; for the free-floating base the
// base twist the model predicts must give zero total momentum, rotors included (eqs. 23-26); the
// attitude-controlled (reaction-wheel, eq. 27) variant takes the base's body rates as coordinates.
// Exactly: H_q,theta_m strictly upper triangular for the fixed base (31a), not free-floating (31b).
#include "generator/analysis/decoupling_matrix.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "tests/support/reference_dynamics.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace recoverdyn;

namespace {

std::string robot_path(const std::string& name) {
  return std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/flexible_robots/" + name + ".yaml";
}

double value(const Parameter& p, const RobotDescription& robot) {
  return GiNaC::ex_to<GiNaC::numeric>(p.expr.subs(robot.default_substitution()).evalf()).to_double();
}

struct Rotor {
  double n, mass, axial, transverse;
};

struct EnergyAndMomentum {
  double kinetic_energy = 0;
  Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();  // about the world origin
};

void add_body(EnergyAndMomentum& out, double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& v,
              const Eigen::Matrix3d& inertia, const Eigen::Vector3d& w) {
  out.kinetic_energy += 0.5 * mass * v.squaredNorm() + 0.5 * w.dot(inertia * w);
  out.linear += mass * v;
  out.angular += com.cross(mass * v) + inertia * w;
}

// Links and base from the reference's Newton-Euler forward pass, rotors from their carriers.
EnergyAndMomentum reference_energy(const reference::NumericRobot& robot, const std::vector<Rotor>& rotors,
                                   const reference::BaseMotion& base, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& motor_rates) {
  const std::size_t n = robot.joint_count();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  const reference::NewtonEulerResult r = reference::newton_euler(robot, base, q, qd, zero, false);
  EnergyAndMomentum out;
  const std::size_t first = robot.mode == BaseMode::fixed ? 1 : 0;  // a fixed base does not move
  for (std::size_t k = first; k <= n; ++k) {
    const reference::BodyState& b = r.bodies[k];
    add_body(out, b.mass, b.com, b.com_velocity, b.inertia, b.angular_velocity);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const reference::BodyState& carrier = r.bodies[i];  // body i-1 in the paper's numbering
    const reference::BodyState& driven = r.bodies[i + 1];
    const Eigen::Vector3d at = driven.origin;  // joint i+1's origin, on its axis
    const Eigen::Vector3d axis = driven.rotation * robot.joints[i].axis;
    const Eigen::Vector3d v = carrier.com_velocity + carrier.angular_velocity.cross(at - carrier.com);
    const Eigen::Vector3d w = carrier.angular_velocity + rotors[i].n * motor_rates[static_cast<Eigen::Index>(i)] * axis;
    const Eigen::Matrix3d inertia = rotors[i].axial * axis * axis.transpose() +
                                    rotors[i].transverse * (Eigen::Matrix3d::Identity() - axis * axis.transpose());
    add_body(out, rotors[i].mass, at, v, inertia, w);
  }
  return out;
}

// The free-floating test robot with another base mode (same spacecraft and arm).
RobotDescription with_base_mode(const std::string& name, const std::string& mode) {
  std::ifstream in(robot_path(name));
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "mode: free-floating";
  s.replace(s.find(from), from.size(), "mode: " + mode);
  return parse_robot_description(s, name + "_" + mode + ".yaml");
}

struct Fixture {
  RobotDescription robot;
  SymbolicDynamics dynamics;
  reference::NumericRobot numeric;
  std::vector<Rotor> rotors;
  explicit Fixture(const std::string& name, const std::string& base_mode = "")
      : robot(base_mode.empty() ? read_robot_description(robot_path(name)) : with_base_mode(name, base_mode)), dynamics(derive_dynamics(robot)), numeric(reference::numeric_robot(robot)) {
    // The rigid reference must not see the rotors' masses: they are separate bodies here.
    for (const LinkDescription& link : robot.links)
      rotors.push_back({value(link.motor->gear_ratio, robot), value(link.motor->rotor_mass, robot),
                        value(link.motor->rotor_inertia, robot), value(link.motor->rotor_inertia_transverse, robot)});
  }
};

}  // namespace

TEST_CASE("spatial flexible joints: kinetic energy of links and rotors equals 1/2 Theta_dot' H Theta_dot",
          "[flexible][spatial]") {
  for (const auto& [name, mode] : std::vector<std::pair<std::string, std::string>>{
           {"spatial_3r_fixed", ""}, {"spatial_3r_free_floating", ""}, {"spatial_3r_free_floating", "attitude-controlled"}}) {
    Fixture f(name, mode);
    const std::size_t n = f.robot.links.size();
    // [q; theta_m] after the base (fixed or eliminated); attitude-controlled: the base's body
    // angular velocity first (eq. 27), its translation eliminated.
    const bool attitude = f.robot.base.mode == BaseMode::attitude_controlled;
    const std::size_t offset = attitude ? 3 : 0, dof = offset + 2 * n;
    REQUIRE(f.dynamics.dof() == dof);
    DynamicsEvaluator evaluator(f.dynamics);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> angle(-3, 3), rate(-2, 2);
    for (int sample = 0; sample < 40; ++sample) {
      std::vector<double> theta(dof), theta_dot(dof);
      for (auto& x : theta) x = angle(rng);
      for (auto& x : theta_dot) x = rate(rng);
      const NumericDynamics model = evaluator.evaluate(theta, theta_dot);
      Eigen::VectorXd q(n), qd(n), motor_rates(n), all_rates(dof);
      for (std::size_t i = 0; i < n; ++i) {
        q[i] = theta[offset + i], qd[i] = theta_dot[offset + i], motor_rates[i] = theta_dot[offset + n + i];
      }
      for (std::size_t i = 0; i < dof; ++i) all_rates[i] = theta_dot[i];
      Eigen::MatrixXd H(dof, dof);
      for (std::size_t r = 0; r < dof; ++r)
        for (std::size_t c = 0; c < dof; ++c) H(r, c) = model.H[r][c];
      reference::BaseMotion base;  // base frame = world at this instant
      if (f.robot.base.mode == BaseMode::free_floating) {
        REQUIRE(model.base_linear_velocity);
        REQUIRE(model.base_angular_velocity);
        for (int k = 0; k < 3; ++k) {
          base.velocity[k] = (*model.base_linear_velocity)[static_cast<std::size_t>(k)];
          base.angular_velocity[k] = (*model.base_angular_velocity)[static_cast<std::size_t>(k)];
        }
      }
      if (attitude) {
        // The base turns with the commanded body rates; its CM velocity is whatever keeps the
        // linear momentum zero: a uniform velocity v0 adds M v0 to it, so v0 = -P(v0 = 0) / M.
        for (int k = 0; k < 3; ++k) base.angular_velocity[k] = theta_dot[static_cast<std::size_t>(k)];
        double total_mass = f.numeric.base.mass;
        for (std::size_t i = 0; i < n; ++i) total_mass += f.numeric.links[i].mass + f.rotors[i].mass;
        base.velocity = -reference_energy(f.numeric, f.rotors, base, q, qd, motor_rates).linear / total_mass;
      }
      const EnergyAndMomentum ref = reference_energy(f.numeric, f.rotors, base, q, qd, motor_rates);
      CAPTURE(name, mode, sample);
      CHECK(0.5 * all_rates.dot(H * all_rates) == Approx(ref.kinetic_energy).epsilon(1e-10));
      CHECK(model.kinetic_energy == Approx(ref.kinetic_energy).epsilon(1e-10));
      const double scale = std::sqrt(2 * ref.kinetic_energy) * 10;
      // Zero momentum, rotors included, is what eliminated the free-floating base (eqs. 23-26).
      if (f.robot.base.mode == BaseMode::free_floating) {
        CHECK(ref.linear.norm() < 1e-10 * scale);
        CHECK(ref.angular.norm() < 1e-10 * scale);
      }
    }
  }
}

TEST_CASE("spatial flexible joints: H_q,theta_m strictly upper triangular exactly on a fixed base only (31a, 31b)",
          "[flexible][spatial]") {
  Fixture fixed("spatial_3r_fixed");
  const FlexibleStructure a = flexible_structure(fixed.dynamics);
  CHECK(a.coupling_strictly_upper_triangular);
  Fixture floating("spatial_3r_free_floating");
  const FlexibleStructure b = flexible_structure(floating.dynamics);
  CHECK_FALSE(b.coupling_strictly_upper_triangular);
  INFO("methods: " << a.triangularity_method << ", " << b.triangularity_method);
  CHECK(!a.triangularity_method.empty());
}
