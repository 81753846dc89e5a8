#include "tests/peers/support/dart_peer.hpp"

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Inertia.hpp>
#include <dart/dynamics/PrismaticJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <stdexcept>
#include <vector>

namespace recoverdyn::peers {

namespace {

using namespace dart::dynamics;

Inertia inertia(const PeerBody& b) { return Inertia(b.mass, b.com, b.inertia); }

}  // namespace

SkeletonPtr make_dart_skeleton(const PeerRobot& robot) {
  SkeletonPtr skeleton = Skeleton::create(robot.name);
  const bool floating = robot.moving_base();
  BodyNode* base = nullptr;  // the world
  if (floating) {
    FreeJoint::Properties joint;
    joint.mName = "base";
    BodyNode::Properties body;
    body.mName = "base";
    body.mInertia = inertia(robot.base);
    base = skeleton->createJointAndBodyNodePair<FreeJoint>(nullptr, joint, body).second;
  }
  std::vector<BodyNode*> bodies;  // link k's body node; links are listed parents first
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    const PeerLink& link = robot.links[k];
    BodyNode* parent = robot.parent(k) < 0 ? base : bodies.at(static_cast<std::size_t>(robot.parent(k)));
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
      bodies.push_back(skeleton->createJointAndBodyNodePair<PrismaticJoint>(parent, joint, body).second);
    } else {
      RevoluteJoint::Properties joint;
      joint.mName = link.joint_name;
      joint.mAxis = link.axis;
      joint.mT_ParentBodyToJoint = link.placement;
      joint.mT_ChildBodyToJoint = Eigen::Isometry3d::Identity();
      bodies.push_back(skeleton->createJointAndBodyNodePair<RevoluteJoint>(parent, joint, body).second);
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
    // DART keeps each tree's dofs together (a fixed base with two arms is two trees on the
    // world), which need not be recoverdyn's parents-first order: the skeleton index of each.
    for (int i = 0; i < (floating_ ? 6 : 0); ++i) dof_.push_back(i);
    for (const PeerLink& link : robot.links) {
      const DegreeOfFreedom* dof = skeleton_->getDof(link.joint_name);
      if (!dof) throw std::logic_error("DART skeleton has no dof " + link.joint_name);
      dof_.push_back(static_cast<int>(dof->getIndexInSkeleton()));
    }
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
    Eigen::VectorXd engine_positions(velocity_dim()), engine_velocities(velocity_dim());
    for (int i = 0; i < velocity_dim(); ++i) {
      engine_positions[dof_[i]] = positions[i];
      engine_velocities[dof_[i]] = nu[i];
    }
    skeleton_->setPositions(engine_positions);
    skeleton_->setVelocities(engine_velocities);
  }

  Eigen::MatrixXd mass_matrix() override {
    const Eigen::MatrixXd& M = skeleton_->getMassMatrix();
    Eigen::MatrixXd out(velocity_dim(), velocity_dim());
    for (int i = 0; i < velocity_dim(); ++i)
      for (int j = 0; j < velocity_dim(); ++j) out(i, j) = M(dof_[i], dof_[j]);
    return out;
  }
  Eigen::VectorXd bias() override {
    const Eigen::VectorXd& c = skeleton_->getCoriolisAndGravityForces();
    Eigen::VectorXd out(velocity_dim());
    for (int i = 0; i < velocity_dim(); ++i) out[i] = c[dof_[i]];
    return out;
  }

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
  std::vector<int> dof_;  // skeleton index of velocity i (base first, then the links in order)
};

}  // namespace

std::unique_ptr<PeerEngine> make_dart_peer(const PeerRobot& robot) { return std::make_unique<DartPeer>(robot); }

}  // namespace recoverdyn::peers
