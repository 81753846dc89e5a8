// An independent numeric formulation of serial-chain and kinematic-tree dynamics, written from scratch with Eigen
// for the tests. It shares nothing with generator/model or generator/dynamics: it reads the
// (validated) RobotDescription, substitutes the symbol defaults, and then works in doubles
// with the classical recursive Newton-Euler algorithm (Luh, Walker & Paul 1980):
//   * forward pass: link poses, angular velocities/accelerations and origin accelerations;
//   * backward pass: the wrench each joint transmits to its subtree (the link and every link
//     mounted on it, directly or not); joint torques are its axis components, the base "joint"
//     (floating and free-floating bases) gets the sum of the wrenches of every branch on it.
// A tree is given by each joint's parent link (Featherstone's lambda(i) < i, links listed parents
// first); a joint on the base sits in its branch's own mount frame.
// The inertia matrix follows column by column from unit accelerations with zero velocity
// (H e_j = RNEA(q, 0, e_j) without gravity), the bias C(q, qd) qd from RNEA with zero
// acceleration, g(q) from RNEA at rest in the gravity field. For free-floating bases the base
// is eliminated by zero momentum: H* = H_qq - H_bq^T H_bb^-1 H_bq, base twist
// -H_bb^-1 H_bq qd, and (Routh reduction at zero momentum) the reduced bias
// C* qd = c_q - H_bq^T H_bb^-1 c_b with the full-system bias c evaluated at that base twist.
//
// Conventions (those of the descriptions, see robots/*.yaml headers): the base frame origin is
// the base CM; joint k sits at xyz (in its parent's frame), rotated by R = Rz(y) Ry(p) Rx(r),
// then turns about / slides along `axis`. A planar description is the spatial chain with every
// joint about z and every position in the x-y plane.
#pragma once

#include "generator/description/robot_description.hpp"

#include <Eigen/Dense>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace recoverdyn::reference {

struct NumericBody {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       // CM in the body frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the CM, body axes
};

// The placement of a branch on the base: base frame -> the frame its first joint is placed in.
struct NumericMount {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

struct NumericJoint {
  // The link this joint is mounted on (-1: the base); unset, the previous link (serial chain).
  std::optional<int> parent;
  // A joint on the base: its branch's mount; unset, the robot's mount.
  std::optional<NumericMount> mount;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();           // in the parent's frame
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // parent frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // joint frame
  bool revolute = true;
};

// The description with every parameter a double (symbol defaults, or overrides).
struct NumericRobot {
  bool planar = false;
  BaseMode mode = BaseMode::fixed;
  NumericBody base;
  Eigen::Vector3d mount_xyz = Eigen::Vector3d::Zero();
  Eigen::Matrix3d mount_rotation = Eigen::Matrix3d::Identity();
  std::vector<NumericJoint> joints;
  std::vector<NumericBody> links;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  // world (= base) frame, fixed bases
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();      // end-effector point, tip link frame
  int tip_link = -1;                                  // -1: the last link
  struct Point {
    std::string name;
    std::size_t link = 0;
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // in the link's frame
  };
  std::vector<Point> end_effectors;  // the description's named end effectors (file order)

  std::size_t joint_count() const { return joints.size(); }
  // Parent link of joint k (-1: the base), the serial default resolved.
  int parent(std::size_t k) const { return joints[k].parent.value_or(static_cast<int>(k) - 1); }
  std::size_t tip_index() const { return tip_link < 0 ? joints.size() - 1 : static_cast<std::size_t>(tip_link); }
  // Size of the base twist in the model: 0 (fixed), planar 3 (vx, vy, w), spatial 6 (v, w).
  std::size_t base_dim() const { return mode == BaseMode::fixed ? 0 : (planar ? 3 : 6); }
};

NumericRobot numeric_robot(const RobotDescription& robot, const std::map<std::string, double>& overrides = {});

// Motion of the base body, all vectors in world components at this instant.
struct BaseMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // base frame -> world
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // base CM (= base frame origin)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // of the base CM
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  // of the base CM
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();
};

struct BodyState {
  Eigen::Matrix3d rotation;  // body frame -> world
  Eigen::Vector3d origin;    // body frame origin, world
  Eigen::Vector3d com;       // CM, world
  Eigen::Vector3d com_velocity;
  Eigen::Vector3d angular_velocity;
  Eigen::Matrix3d inertia;   // about the CM, world axes
  double mass = 0;
};

struct NewtonEulerResult {
  Eigen::Vector3d base_force = Eigen::Vector3d::Zero();   // wrench the base needs, world axes,
  Eigen::Vector3d base_torque = Eigen::Vector3d::Zero();  // torque about the base CM
  Eigen::VectorXd joint_forces;                           // joint torques / forces
  std::vector<BodyState> bodies;                          // [0] base, [k] link k
  Eigen::Vector3d end_effector = Eigen::Vector3d::Zero(); // world
  std::vector<Eigen::Vector3d> end_effectors;             // world, NumericRobot::end_effectors order
};

// Recursive Newton-Euler: the generalized forces that produce the given motion.
NewtonEulerResult newton_euler(const NumericRobot& robot, const BaseMotion& base, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, bool with_gravity);

// The equations of motion in the model's coordinates (those of SymbolicDynamics):
//   fixed          joints
//   floating       planar: world x0, y0, theta0 then joints (q = [x0, y0, theta0, q...]);
//                  spatial: base body twist (v, w) in the base frame as quasi-velocities, then
//                  joints (q = joints only; qd = [v, w, qd_joints])
//   free-floating  joints (base eliminated); also the full system with the base twist first.
//   attitude-controlled  base rotation (planar theta0; spatial body angular velocity) then
//                  joints; the base translation eliminated by zero linear momentum.
struct ReferenceDynamics {
  Eigen::MatrixXd H;
  Eigen::VectorXd bias;                 // C(q, qd) qd
  std::optional<Eigen::VectorXd> gravity;
  // bases eliminated by momentum conservation only:
  Eigen::MatrixXd full_H;               // base twist (planar vx, vy, w; spatial v, w) first
  Eigen::VectorXd base_twist;           // whole base twist; free-floating: -H_bb^-1 H_bq qd
  Eigen::Vector3d end_effector = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> end_effectors;  // named end effectors, same frame as end_effector
};

class ReferenceModel {
 public:
  explicit ReferenceModel(NumericRobot robot) : robot_(std::move(robot)) {}
  const NumericRobot& robot() const { return robot_; }
  // Number of entries of q and qd in the model's coordinates (see above).
  std::size_t position_dim() const;
  std::size_t velocity_dim() const;
  // Base-twist components eliminated by zero momentum (free-floating: all; attitude-
  // controlled, paper 2 eq. 27: the translation).
  std::size_t eliminated_dim() const;

  ReferenceDynamics evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;

  // The full system (base twist in base-frame components + joints) at a base at rest pose:
  // H and bias for the twist nu = [base twist; qd]. Only for moving bases.
  Eigen::MatrixXd full_inertia(const Eigen::VectorXd& joint_q) const;
  Eigen::VectorXd full_bias(const Eigen::VectorXd& joint_q, const Eigen::VectorXd& nu) const;
  // Free-floating reduced inertia H*(q) = H_qq - H_bq^T H_bb^-1 H_bq.
  Eigen::MatrixXd reduced_inertia(const Eigen::VectorXd& joint_q) const;

  // Total linear momentum and angular momentum about the base CM (base-frame components) of
  // base + links when the base moves with the twist `base_twist` and the joints with qd.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> momentum(const Eigen::VectorXd& joint_q,
                                                       const Eigen::VectorXd& base_twist,
                                                       const Eigen::VectorXd& qd) const;

 private:
  BaseMotion body_twist_motion(const Eigen::VectorXd& nu, const Eigen::VectorXd& nu_dot) const;
  Eigen::VectorXd generalized_body_twist(const NewtonEulerResult& r) const;
  NumericRobot robot_;
};

// Christoffel-symbol bias sum_jk c_ijk qd_j qd_k of a configuration-dependent inertia matrix,
// with dH/dq_k from 4th-order central differences (step h): independent of any symbolic model.
Eigen::VectorXd christoffel_bias_by_differences(const std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>& inertia,
                                                const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                                double step = 1e-3);

}  // namespace recoverdyn::reference
