// Kinematic trees written as branches (tests/dynamics/tree_robots.hpp: planar and spatial, fixed
// in gravity and free-floating, fingers on a middle link, a prismatic finger) against the
// independent reference dynamics (tests/support/reference_dynamics: Newton-Euler over the parent
// array in doubles, no generator code), on both of the generator's paths:
//   * the recursions (RecursiveEvaluator: CRBA and Newton-Euler over lambda(i), the free-floating
//     base eliminated in closed form);
//   * the Lagrangian model (derive_dynamics: H from the body Jacobians, evaluated on its tape).
// To 1e-10: H, C(q, qd) qd, g(q) (fixed base), every named end effector; free-floating: the base
// twist of the momentum reduction, with which the total momentum of base + every branch vanishes
// (paper 1 eqs. A2-A4 hold for the whole tree). The same trees on a floating (thruster-actuated)
// base: the Lagrangian model's full H and bias.
#include "tests/dynamics/tree_robots.hpp"
#include "tests/support/reference_dynamics.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kRelative = 1e-10;
constexpr int kStates = 6;

MatrixXd to_matrix(const std::vector<std::vector<double>>& m) {
  MatrixXd out(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.size()));
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m[i][j];
  return out;
}
VectorXd to_vector(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }
std::vector<double> to_std(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// Relative error with a floor at the quantity's natural scale (entries that vanish at a state).
double relative_error(const VectorXd& a, const VectorXd& b, double scale) {
  return (a - b).norm() / std::max({a.norm(), b.norm(), scale});
}

struct Errors {
  double H = 0, bias = 0, gravity = 0, end_effector = 0, base_twist = 0, momentum = 0;
};

void keep_max(Errors& into, const Errors& e) {
  into.H = std::max(into.H, e.H);
  into.bias = std::max(into.bias, e.bias);
  into.gravity = std::max(into.gravity, e.gravity);
  into.end_effector = std::max(into.end_effector, e.end_effector);
  into.base_twist = std::max(into.base_twist, e.base_twist);
  into.momentum = std::max(into.momentum, e.momentum);
}

// A generator evaluation (either path) against the reference at one state.
Errors compare(const NumericDynamics& gen, const reference::ReferenceModel& ref, const VectorXd& q, const VectorXd& qd) {
  const reference::ReferenceDynamics num = ref.evaluate(q, qd);
  Errors e;
  const double h = num.H.norm(), v = qd.squaredNorm();
  e.H = (to_matrix(gen.H) - num.H).norm() / h;
  e.bias = relative_error(to_vector(gen.bias), num.bias, h * v);
  e.end_effector = relative_error(to_vector(gen.end_effector), num.end_effector, 1.0);
  REQUIRE(gen.gravity.has_value() == num.gravity.has_value());
  if (num.gravity) e.gravity = relative_error(to_vector(*gen.gravity), *num.gravity, h * 9.81);
  if (ref.robot().mode == BaseMode::free_floating) {
    REQUIRE(gen.base_angular_velocity.has_value());
    REQUIRE(gen.base_linear_velocity.has_value());
    const VectorXd w0 = to_vector(*gen.base_angular_velocity), v0 = to_vector(*gen.base_linear_velocity);
    VectorXd twist(v0.size() + w0.size());
    twist << v0, w0;
    e.base_twist = relative_error(twist, num.base_twist, qd.norm());
    auto [linear, angular] = ref.momentum(q, twist, qd);
    e.momentum = std::max(linear.norm(), angular.norm()) / (num.full_H.norm() * qd.norm());
  }
  return e;
}

// Named end effectors of the symbolic kinematics (base frame) at q, with the design defaults.
std::vector<Eigen::Vector3d> symbolic_end_effectors(const RobotDescription& robot, const SymbolicDynamics& d,
                                                    const VectorXd& q) {
  GiNaC::exmap at = robot.default_substitution();
  const auto& joints = d.kinematics.joints;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const double qk = q[static_cast<Eigen::Index>(k)];
    if (joints[k].trigonometric()) {
      at[joints[k].c] = std::cos(qk);
      at[joints[k].s] = std::sin(qk);
    } else {
      at[joints[k].q] = qk;
    }
  }
  std::vector<Eigen::Vector3d> out;
  for (const auto& point : d.kinematics.end_effectors) {
    Eigen::Vector3d p;
    for (unsigned r = 0; r < 3; ++r)
      p[r] = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(point.position(r, 0).subs(at))).to_double();
    out.push_back(p);
  }
  return out;
}

void random_state(std::mt19937& rng, const RobotDescription& robot, VectorXd& q, VectorXd& qd) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5), slide(-0.2, 0.2);
  const Eigen::Index n = static_cast<Eigen::Index>(robot.links.size());
  q.resize(n);
  qd.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    q[i] = robot.links[static_cast<std::size_t>(i)].joint_type == JointType::prismatic ? slide(rng) : angle(rng);
    qd[i] = rate(rng);
  }
}

void check_tree(const std::string& yaml) {
  const RobotDescription robot = parse_robot_description(yaml);
  REQUIRE(robot.is_tree());
  REQUIRE(recursive_evaluation_applies(robot));
  const reference::ReferenceModel ref(reference::numeric_robot(robot));
  REQUIRE(ref.velocity_dim() == robot.links.size());
  const RecursiveEvaluator recursive(robot);
  const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
  const DynamicsEvaluator symbolic(d);
  REQUIRE(d.dof() == robot.links.size());
  REQUIRE(d.kinematics.end_effectors.size() == robot.end_effectors.size());

  Errors by_recursion, by_lagrangian;
  std::mt19937 rng(15);
  for (int sample = 0; sample < kStates; ++sample) {
    VectorXd q, qd;
    random_state(rng, robot, q, qd);
    INFO("state " << sample << ": q = " << q.transpose() << ", qd = " << qd.transpose());
    keep_max(by_recursion, compare(recursive.evaluate(to_std(q), to_std(qd)), ref, q, qd));
    keep_max(by_lagrangian, compare(symbolic.evaluate(to_std(q), to_std(qd)), ref, q, qd));
    const std::vector<Eigen::Vector3d> points = symbolic_end_effectors(robot, d, q);
    const reference::ReferenceDynamics num = ref.evaluate(q, qd);
    REQUIRE(num.end_effectors.size() == points.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      by_lagrangian.end_effector = std::max(by_lagrangian.end_effector, (points[k] - num.end_effectors[k]).norm());
    if (sample < 2) {
      // The reference on its own: its Newton-Euler bias over the tree is the Christoffel bias
      // of its own H (free-floating: of H*, the Routh reduction at zero momentum), by differences.
      const bool free_floating = robot.base.mode == BaseMode::free_floating;
      const VectorXd by_differences = reference::christoffel_bias_by_differences(
          [&](const VectorXd& p) { return free_floating ? ref.reduced_inertia(p) : ref.evaluate(p, VectorXd::Zero(p.size())).H; },
          q, qd);
      CHECK(relative_error(by_differences, num.bias, num.H.norm() * qd.squaredNorm()) <= 1e-8);
    }
  }
  for (const auto& [path, e] : {std::pair<const char*, Errors>{"recursions", by_recursion}, {"Lagrangian", by_lagrangian}}) {
    INFO(robot.name << " (" << to_string(robot.base.mode) << "), " << path << ": max relative error H " << e.H
                    << ", C qd " << e.bias << ", g " << e.gravity << ", end effectors " << e.end_effector
                    << ", base twist " << e.base_twist << ", momentum " << e.momentum);
    CHECK(e.H <= kRelative);
    CHECK(e.bias <= kRelative);
    CHECK(e.gravity <= kRelative);
    CHECK(e.end_effector <= kRelative);
    CHECK(e.base_twist <= kRelative);
    CHECK(e.momentum <= 1e-12);
  }
}

// A floating base (thrusters: the base coordinates kept): the Lagrangian model's full H and
// bias, base rows first (planar world-frame x0, y0, theta0; spatial the base-frame twist).
void check_floating_tree(const std::string& free_floating_yaml) {
  std::string yaml = free_floating_yaml;
  yaml.replace(yaml.find("mode: free-floating"), 19, "mode: floating");
  const RobotDescription robot = parse_robot_description(yaml);
  REQUIRE(robot.base.mode == BaseMode::floating);
  const reference::ReferenceModel ref(reference::numeric_robot(robot));
  const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
  const DynamicsEvaluator symbolic(d);
  const std::size_t n_pos = ref.position_dim(), n_vel = ref.velocity_dim(), n = robot.links.size();
  REQUIRE(d.dof() == n_vel);
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5), offset(-1, 1);
  Errors e;
  for (int sample = 0; sample < kStates; ++sample) {
    VectorXd joints_q, joints_qd;
    random_state(rng, robot, joints_q, joints_qd);
    // The model takes one q per row of H (quasi-velocity rows: unused); the reference its own.
    VectorXd q_ref(static_cast<Eigen::Index>(n_pos)), qd(static_cast<Eigen::Index>(n_vel));
    for (Eigen::Index i = 0; i < qd.size(); ++i) qd[i] = rate(rng);
    qd.tail(static_cast<Eigen::Index>(n)) = joints_qd;
    q_ref.tail(static_cast<Eigen::Index>(n)) = joints_q;
    if (n_pos > n) q_ref.head<3>() << offset(rng), offset(rng), angle(rng);  // planar x0, y0, theta0
    std::vector<double> q_model(n_vel, 0.0);
    for (std::size_t i = 0; i < n_pos; ++i) q_model[n_vel - n_pos + i] = q_ref[static_cast<Eigen::Index>(i)];
    INFO("state " << sample << ": q = " << q_ref.transpose() << ", qd = " << qd.transpose());
    keep_max(e, compare(symbolic.evaluate(q_model, to_std(qd)), ref, q_ref, qd));
  }
  INFO(robot.name << " (floating), Lagrangian: max relative error H " << e.H << ", bias " << e.bias << ", end effector "
                  << e.end_effector);
  CHECK(e.H <= kRelative);
  CHECK(e.bias <= kRelative);
  CHECK(e.end_effector <= kRelative);
}

}  // namespace

TEST_CASE("planar trees agree with the independent reference on both paths", "[tree][independent][recursive]") {
  SECTION("fixed base in gravity") { check_tree(testing::planar_tree_yaml(false)); }
  SECTION("free-floating") { check_tree(testing::planar_tree_yaml(true)); }
  SECTION("floating (Lagrangian model)") { check_floating_tree(testing::planar_tree_yaml(true)); }
}

TEST_CASE("spatial trees agree with the independent reference on both paths", "[tree][independent][recursive]") {
  SECTION("fixed base in gravity") { check_tree(testing::spatial_tree_yaml(false)); }
  SECTION("free-floating") { check_tree(testing::spatial_tree_yaml(true)); }
  SECTION("floating (Lagrangian model)") { check_floating_tree(testing::spatial_tree_yaml(true)); }
}
