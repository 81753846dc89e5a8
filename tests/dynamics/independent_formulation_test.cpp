// The symbolic model (derive_dynamics -> DynamicsEvaluator) against an independent numeric
// formulation (tests/support/reference_dynamics: recursive Newton-Euler in doubles, sharing no
// code with generator/model or generator/dynamics), for every robot in robots/*.yaml and the
// floating-base test robots, at 50 random states each:
//   H, C(q, qd) qd, g(q) (gravity robots), the end-effector position;
//   free-floating: the reduced H* and C* qd, the base twist -H_bb^-1 H_bq qd, and zero total
//   linear and angular momentum of base + links (the premise of eqs. A2-A4);
//   and C* qd against Christoffel symbols of the numeric H* by finite differences, which ties
//   the Routh reduction at zero momentum (reduced Lagrangian 1/2 qd^T H* qd) to the full system.
#include "tests/dynamics/robot_files.hpp"
#include "tests/support/reference_dynamics.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <random>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

constexpr double kRelative = 1e-10;
constexpr int kStates = 50;

bool has_flexible_joints(const RobotDescription& robot) {
  for (const auto& link : robot.links)
    if (link.motor) return true;
  return false;
}

MatrixXd to_matrix(const std::vector<std::vector<double>>& m) {
  MatrixXd out(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.size()));
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m[i][j];
  return out;
}

VectorXd to_vector(const std::vector<double>& v) {
  return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> to_std(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// |a - b| <= tol * max(|a|, |b|, scale): relative, with an absolute floor at the natural scale
// of the quantity (entries of a vector that vanish at some states).
bool close(const VectorXd& a, const VectorXd& b, double scale, double tol = kRelative) {
  return (a - b).norm() <= tol * std::max({a.norm(), b.norm(), scale});
}
bool close(const MatrixXd& a, const MatrixXd& b, double tol = kRelative) {
  return (a - b).norm() <= tol * std::max(a.norm(), b.norm());
}

struct Model {
  RobotDescription robot;
  SymbolicDynamics dynamics;
};

}  // namespace

TEST_CASE("symbolic model agrees with an independent Newton-Euler formulation", "[independent]") {
  const auto files = testing::all_dynamics_test_robots();
  REQUIRE(files.size() >= 6);
  for (const auto& file : files) {
    DYNAMIC_SECTION(std::filesystem::path(file).filename().string()) {
      auto model = std::make_unique<Model>();
      model->robot = read_robot_description(file);
      if (has_flexible_joints(model->robot)) {
        // The reference has no rotors (paper 2 models): tested by the flexible-joint suite.
        SUCCEED("flexible joints: not covered by the rigid reference");
        continue;
      }
      // Long chains and trees (12 joints): the bias from derivatives of H on the tape instead of
      // n^3 symbolic Christoffel symbols, which the smaller robots here and [structure] check.
      model->dynamics = derive_dynamics(model->robot, DerivationOptions{model->robot.links.size() <= 8});
      const SymbolicDynamics& d = model->dynamics;
      DynamicsEvaluator evaluator(d);
      const reference::ReferenceModel ref(reference::numeric_robot(model->robot));
      const std::size_t n_pos = ref.position_dim(), n_vel = ref.velocity_dim();
      REQUIRE(d.dof() == n_vel);
      const bool free_floating = model->robot.base.mode == BaseMode::free_floating;
      const bool quasi_base = d.quasi_velocity_base && model->robot.base.mode == BaseMode::floating;
      INFO("robot " << model->robot.name);

      std::mt19937 rng(20240611);
      std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5), position(-2, 2);
      for (int sample = 0; sample < kStates; ++sample) {
        // State in the model's coordinates; the evaluator takes one q per row of H (a quasi-
        // velocity base has no coordinate behind its rows: those q are unused).
        VectorXd q_ref(static_cast<Eigen::Index>(n_pos)), qd(static_cast<Eigen::Index>(n_vel));
        for (Eigen::Index i = 0; i < q_ref.size(); ++i) {
          const bool linear = model->robot.base.mode == BaseMode::floating && model->robot.geometry == Geometry::planar && i < 2;
          const bool prismatic_joint = [&] {
            Eigen::Index joint = i - static_cast<Eigen::Index>(n_pos - model->robot.links.size());
            return joint >= 0 && model->robot.links[static_cast<std::size_t>(joint)].joint_type == JointType::prismatic;
          }();
          q_ref[i] = linear || prismatic_joint ? 0.5 * position(rng) : angle(rng);
        }
        for (Eigen::Index i = 0; i < qd.size(); ++i) qd[i] = rate(rng);
        std::vector<double> q_model(n_vel, 0.0);
        for (std::size_t i = 0; i < n_pos; ++i) q_model[n_vel - n_pos + i] = q_ref[static_cast<Eigen::Index>(i)];

        NumericDynamics sym = evaluator.evaluate(q_model, to_std(qd));
        reference::ReferenceDynamics num = ref.evaluate(q_ref, qd);
        INFO("state " << sample << ": q = " << q_ref.transpose() << ", qd = " << qd.transpose());

        const MatrixXd H = to_matrix(sym.H);
        CHECK(close(H, num.H));
        // The bias scales like |H| |qd|^2.
        const double bias_scale = num.H.norm() * qd.squaredNorm();
        CHECK(close(to_vector(sym.bias), num.bias, bias_scale));
        CHECK(close(to_vector(sym.end_effector), num.end_effector, 1.0));
        if (num.gravity) {
          REQUIRE(sym.gravity.has_value());
          CHECK(close(to_vector(*sym.gravity), *num.gravity, num.H.norm() * 9.81));
        } else {
          CHECK_FALSE(sym.gravity.has_value());
        }

        if (free_floating) {
          REQUIRE(sym.base_angular_velocity.has_value());
          REQUIRE(sym.base_linear_velocity.has_value());
          const VectorXd w0 = to_vector(*sym.base_angular_velocity), v0 = to_vector(*sym.base_linear_velocity);
          VectorXd base_twist(v0.size() + w0.size());
          base_twist << v0, w0;
          CHECK(close(base_twist, num.base_twist, qd.norm()));

          // Zero total momentum with the generator's base twist (computed from body velocities
          // of the reference kinematics).
          auto [linear, angular] = ref.momentum(q_ref, base_twist, qd);
          const double momentum_scale = num.full_H.norm() * qd.norm();
          CHECK(linear.norm() <= 1e-12 * momentum_scale);
          CHECK(angular.norm() <= 1e-12 * momentum_scale);

          // Reduced bias vs Christoffel symbols of H* by finite differences (no generator).
          if (sample < 10) {
            VectorXd by_differences = reference::christoffel_bias_by_differences(
                [&](const VectorXd& p) { return ref.reduced_inertia(p); }, q_ref, qd);
            CHECK(close(by_differences, num.bias, bias_scale, 1e-8));
            CHECK(close(by_differences, to_vector(sym.bias), bias_scale, 1e-8));
          }
        }
        if (quasi_base) {
          // H of a body-twist base does not depend on the base pose: only joint angles matter,
          // and the bias carries the Euler-Poincare terms (w x p_v; w x p_w + v x p_v). With
          // the joints locked (qd_joints = 0) the base moves as one rigid body and the bias is
          // exactly those terms of the composite body.
          VectorXd locked = qd;
          locked.tail(static_cast<Eigen::Index>(model->robot.links.size())).setZero();
          NumericDynamics sym_locked = evaluator.evaluate(q_model, to_std(locked));
          const MatrixXd Hb = H.topLeftCorner(6, 6);
          const VectorXd p = Hb * locked.head(6);
          const Eigen::Vector3d v = locked.segment<3>(0), w = locked.segment<3>(3);
          const Eigen::Vector3d pv = p.segment<3>(0), pw = p.segment<3>(3);
          VectorXd expected_base(6);
          expected_base << w.cross(pv), w.cross(pw) + v.cross(pv);
          CHECK(close(to_vector(sym_locked.bias).head(6), expected_base, Hb.norm() * locked.squaredNorm()));
        }
      }
    }
  }
}

TEST_CASE("reference formulation: finite-difference Christoffel bias matches Newton-Euler for fixed and floating bases",
          "[independent][reference]") {
  // Sanity of the reference itself: for a model whose H depends on q only through the joints
  // (fixed base), the Newton-Euler bias equals the Christoffel bias of its own H.
  for (const char* name : {"pd1991_fixed_2link.yaml", "pd1991_decoupled_axis.yaml", "iiwa7_fixed.yaml"}) {
    DYNAMIC_SECTION(name) {
      RobotDescription robot = read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name);
      const reference::ReferenceModel ref(reference::numeric_robot(robot));
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5);
      const Eigen::Index n = static_cast<Eigen::Index>(ref.velocity_dim());
      for (int sample = 0; sample < 5; ++sample) {
        VectorXd q(n), qd(n);
        for (Eigen::Index i = 0; i < n; ++i) {
          q[i] = angle(rng);
          qd[i] = rate(rng);
        }
        reference::ReferenceDynamics num = ref.evaluate(q, qd);
        VectorXd fd = reference::christoffel_bias_by_differences(
            [&](const VectorXd& p) { return ref.evaluate(p, VectorXd::Zero(n)).H; }, q, qd);
        CHECK(close(fd, num.bias, num.H.norm() * qd.squaredNorm(), 1e-8));
        CHECK((num.H - num.H.transpose()).norm() <= 1e-12 * num.H.norm());
      }
    }
  }
}

TEST_CASE("the comparison has teeth: a 2 % change of one parameter is detected", "[independent][reference]") {
  // Same description, reference built with l2 = 0.459 instead of the default 0.45: H must differ
  // far beyond the agreement tolerance, so agreement above is not an artefact of shared code.
  const std::string file = std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/floating_robots/planar_floating_rrp.yaml";
  RobotDescription robot = read_robot_description(file);
  SymbolicDynamics d = derive_dynamics(robot);
  DynamicsEvaluator evaluator(d);
  const reference::ReferenceModel changed(reference::numeric_robot(robot, {{"l2", 0.459}}));
  const reference::ReferenceModel same(reference::numeric_robot(robot));
  VectorXd q(6), qd(6);
  q << 0.1, -0.2, 0.7, 0.4, -1.1, 0.05;
  qd << 0.3, 0.2, -0.5, 1.0, 0.7, -0.4;
  NumericDynamics sym = evaluator.evaluate(to_std(q), to_std(qd));
  CHECK(close(to_matrix(sym.H), same.evaluate(q, qd).H));
  CHECK_FALSE(close(to_matrix(sym.H), changed.evaluate(q, qd).H, 1e-4));
}
