#include "tests/peers/support/kdl_peer.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <stdexcept>

namespace recoverdyn::peers {

namespace {

KDL::Vector kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::Frame kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
                    kdl(Eigen::Vector3d(t.translation())));
}

KDL::RigidBodyInertia kdl(const PeerBody& b) {
  const Eigen::Matrix3d& I = b.inertia;
  // RotationalInertia(ixx, iyy, izz, ixy, ixz, iyz) about the CM; KDL moves it to the frame origin.
  return KDL::RigidBodyInertia(b.mass, kdl(b.com), KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

}  // namespace

KDL::Chain make_kdl_chain(const PeerRobot& robot) {
  if (robot.moving_base()) throw std::invalid_argument("the KDL peer models fixed bases only");
  for (std::size_t k = 0; k < robot.links.size(); ++k)
    if (robot.parent(k) != static_cast<int>(k) - 1) throw std::invalid_argument("the KDL peer models serial chains only (a KDL::Chain)");
  KDL::Chain c;
  for (const PeerLink& link : robot.links) {
    // Rotation about (or translation along) the placed axis through the placed origin, both in
    // the parent frame: pose(q) = Rot(R a, q) about p, then (R, p) = placement * Rot(a, q); a
    // slide gives (R, p + q R a) = placement * Trans(q a).
    const Eigen::Vector3d origin = link.placement.translation();
    const Eigen::Vector3d axis = link.placement.linear() * link.axis;
    KDL::Joint joint(link.joint_name, kdl(origin), kdl(axis), link.prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    c.addSegment(KDL::Segment(link.body_name, joint, kdl(link.placement), kdl(link.body)));
  }
  return c;
}

namespace {

class KdlPeer final : public PeerEngine {
 public:
  explicit KdlPeer(const PeerRobot& robot)
      : joints_(robot.joint_count()), chain_(make_kdl_chain(robot)), solver_(chain_, kdl(robot.gravity)), q_(joints_), qd_(joints_) {
    if (static_cast<int>(chain_.getNrOfJoints()) != joints_) throw std::logic_error("KDL chain has an unexpected number of joints");
  }

  std::string name() const override { return "KDL"; }
  int velocity_dim() const override { return joints_; }

  void set_state(const BasePose&, const Eigen::VectorXd& q, const Eigen::VectorXd& nu) override {
    q_.data = q;
    qd_.data = nu;
  }
  Eigen::MatrixXd mass_matrix() override {
    KDL::JntSpaceInertiaMatrix H(joints_);
    if (solver_.JntToMass(q_, H) < 0) throw std::runtime_error("KDL JntToMass failed");
    return H.data;
  }
  Eigen::VectorXd bias() override {
    KDL::JntArray coriolis(joints_), gravity(joints_);
    if (solver_.JntToCoriolis(q_, qd_, coriolis) < 0 || solver_.JntToGravity(q_, gravity) < 0)
      throw std::runtime_error("KDL ChainDynParam failed");
    return coriolis.data + gravity.data;
  }
  Matrix6d base_velocity_map(const BasePose&) const override { throw std::logic_error("KDL peer has no base"); }
  Matrix6d base_velocity_map_rate(const BasePose&, const Eigen::Vector3d&) const override {
    throw std::logic_error("KDL peer has no base");
  }

 private:
  int joints_;
  KDL::Chain chain_;
  KDL::ChainDynParam solver_;
  KDL::JntArray q_, qd_;
};

}  // namespace

std::unique_ptr<PeerEngine> make_kdl_peer(const PeerRobot& robot) { return std::make_unique<KdlPeer>(robot); }

}  // namespace recoverdyn::peers
