#include "tests/peers/support/dart_peer.hpp"

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <stdexcept>

namespace recoverdyn::peers {

namespace {

using namespace dart::dynamics;

Inertia inertia(const PeerBody& b) { return Inertia(b.mass, b.com, b.inertia); }

}  // namespace

SkeletonPtr make_dart_skeleton(const PeerRobot& robot) {
  SkeletonPtr skeleton = Skeleton::create(robot.name);
  const bool floating = robot.moving_base();
  BodyNode* parent = nullptr;  // the world
  if (floating) {
    FreeJoint::Properties joint;
    joint.mName = "base";
    BodyNode::Properties body;
    body.mName = "base";
    body.mInertia = inertia(robot.base);
    parent = skeleton->createJointAndBodyNodePair<FreeJoint>(nullptr, joint, body).second;
  }
  for (const PeerLink& link : robot.links) {
    // Child body frame = parent * placement * Rot(axis, q) (or * Trans(q axis)): the joint frame
    // coincides with the child body frame (identity child-to-joint transform).
    BodyNode::Properties body;
    body.mName = link.body_name;
    body.mInertia = inertia(link.body);
    if (link.prismatic) {
      PrismaticJoint::Properties joint;
      joint.mName = link.joint_name;
      joint.mAxis = link.axis;
      joint.mT_ParentBodyToJoint = link.placement;
      joint.mT_ChildBodyToJoint = Eigen::Isometry3d::Identity();
      parent = skeleton->createJointAndBodyNodePair<PrismaticJoint>(parent, joint, body).second;
    } else {
      RevoluteJoint::Properties joint;
      joint.mName = link.joint_name;
      joint.mAxis = link.axis;
      joint.mT_ParentBodyToJoint = link.placement;
      joint.mT_ChildBodyToJoint = Eigen::Isometry3d::Identity();
      parent = skeleton->createJointAndBodyNodePair<RevoluteJoint>(parent, joint, body).second;
    }
  }
  skeleton->setGravity(robot.gravity);
  return skeleton;
}

namespace {

class DartPeer final : public PeerEngine {
 public:
  explicit DartPeer(const PeerRobot& robot)
      : floating_(robot.moving_base()), joints_(robot.joint_count()), skeleton_(make_dart_skeleton(robot)) {
    if (static_cast<int>(skeleton_->getNumDofs()) != velocity_dim())
      throw std::logic_error("DART skeleton has an unexpected number of dofs");
  }

  std::string name() const override { return "DART"; }
  int velocity_dim() const override { return (floating_ ? 6 : 0) + joints_; }

  void set_state(const BasePose& base, const Eigen::VectorXd& q, const Eigen::VectorXd& nu) override {
    Eigen::VectorXd positions(velocity_dim());
    if (floating_) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = base.rotation;
      pose.translation() = base.position;
      positions << FreeJoint::convertToPositions(pose), q;
    } else {
      positions = q;
    }
    skeleton_->setPositions(positions);
    skeleton_->setVelocities(nu);
  }

  Eigen::MatrixXd mass_matrix() override { return skeleton_->getMassMatrix(); }
  Eigen::VectorXd bias() override { return skeleton_->getCoriolisAndGravityForces(); }

  // Body-frame [w; v] is a constant permutation of recoverdyn's [v; w].
  Matrix6d base_velocity_map(const BasePose&) const override {
    Matrix6d t = Matrix6d::Zero();
    t.topRightCorner<3, 3>().setIdentity();
    t.bottomLeftCorner<3, 3>().setIdentity();
    return t;
  }
  Matrix6d base_velocity_map_rate(const BasePose&, const Eigen::Vector3d&) const override { return Matrix6d::Zero(); }

 private:
  bool floating_;
  int joints_;
  SkeletonPtr skeleton_;
};

}  // namespace

std::unique_ptr<PeerEngine> make_dart_peer(const PeerRobot& robot) { return std::make_unique<DartPeer>(robot); }

}  // namespace recoverdyn::peers
