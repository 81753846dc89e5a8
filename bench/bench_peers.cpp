#include "bench/bench_peers.hpp"

#include "tests/peers/support/dart_peer.hpp"
#include "tests/peers/support/kdl_peer.hpp"
#include "tests/peers/support/mujoco_peer.hpp"

#include <dart/dynamics/Skeleton.hpp>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <mujoco/mujoco.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace recoverdyn::bench {

namespace {

// ---------------------------------------------------------------- MuJoCo
// The model is the cross-validation's MJCF (peers::mujoco_mjcf). Timed stages (MuJoCo 2.2 API):
//   H     mj_kinematics, mj_comPos, mj_crb (qM, MuJoCo's sparse storage; mj_fullM not timed)
//   ID    mj_kinematics, mj_comPos, mj_comVel, mj_rne(flg_acc = 1)
//   FD    mj_kinematics, mj_comPos, mj_crb, mj_factorM, mj_comVel, mj_rne(0), mj_solveM
// i.e. exactly the stages of mj_forward / mj_inverse that these quantities need (no collision,
// constraint, actuation, sensor or energy stages).
class MujocoEngine final : public BenchEngine {
 public:
  explicit MujocoEngine(const peers::PeerRobot& robot) : floating_(robot.moving_base()), joints_(robot.joint_count()) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("recoverdyn_bench_" + robot.name + "_" + std::to_string(::getpid()) + ".xml");
    {
      std::ofstream out(path);
      out << peers::mujoco_mjcf(robot);
    }
    char error[1024] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(path);
    if (!model_) throw std::runtime_error(std::string("MuJoCo rejected the model: ") + error);
    data_ = mj_makeData(model_);
    // Base at the origin, identity attitude (the same pose as the other engines).
    if (floating_) data_->qpos[3] = 1.0;
  }
  ~MujocoEngine() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MujocoEngine(const MujocoEngine&) = delete;
  MujocoEngine& operator=(const MujocoEngine&) = delete;
  std::string name() const override { return "MuJoCo"; }
  int velocity_dim() const override { return model_->nv; }

  void mass_matrix(const double* q, double* H) override {
    set_positions(q);
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_crb(model_, data_);
    H[0] = data_->qM[0];
  }
  void inverse_dynamics(const double* q, const double* nu, const double* nud, double* tau) override {
    set_positions(q);
    std::memcpy(data_->qvel, nu, sizeof(double) * model_->nv);
    std::memcpy(data_->qacc, nud, sizeof(double) * model_->nv);
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_comVel(model_, data_);
    mj_rne(model_, data_, 1, tau);
  }
  void forward_dynamics(const double* q, const double* nu, const double* tau, double* nud) override {
    set_positions(q);
    std::memcpy(data_->qvel, nu, sizeof(double) * model_->nv);
    mj_kinematics(model_, data_);
    mj_comPos(model_, data_);
    mj_crb(model_, data_);
    mj_factorM(model_, data_);
    mj_comVel(model_, data_);
    mj_rne(model_, data_, 0, data_->qfrc_bias);
    for (int i = 0; i < model_->nv; ++i) data_->qfrc_smooth[i] = tau[i] - data_->qfrc_bias[i];
    mj_solveM(model_, data_, nud, data_->qfrc_smooth, 1);
  }
  // Dense H for the benchmark's agreement check.
  void dense_mass_matrix(double* H) const { mj_fullM(model_, H, data_->qM); }

 private:
  void set_positions(const double* q) { std::memcpy(data_->qpos + (floating_ ? 7 : 0), q, sizeof(double) * joints_); }
  bool floating_;
  int joints_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// ---------------------------------------------------------------- DART
// The skeleton of tests/peers/support/dart_peer.cpp. Timed: setPositions (+ setVelocities,
// setAccelerations / setForces) and getMassMatrix / computeInverseDynamics /
// computeForwardDynamics (articulated-body algorithm).
class DartEngine final : public BenchEngine {
 public:
  explicit DartEngine(const peers::PeerRobot& robot)
      : floating_(robot.moving_base()), skeleton_(peers::make_dart_skeleton(robot)) {
    const int n = static_cast<int>(skeleton_->getNumDofs());
    positions_ = Eigen::VectorXd::Zero(n);
    vector_ = Eigen::VectorXd::Zero(n);
  }
  std::string name() const override { return "DART"; }
  int velocity_dim() const override { return static_cast<int>(skeleton_->getNumDofs()); }

  void mass_matrix(const double* q, double* H) override {
    set_positions(q);
    const Eigen::MatrixXd& M = skeleton_->getMassMatrix();
    H[0] = M(0, 0);
  }
  void inverse_dynamics(const double* q, const double* nu, const double* nud, double* tau) override {
    set_positions(q);
    const int n = velocity_dim();
    skeleton_->setVelocities(vector_ = Eigen::Map<const Eigen::VectorXd>(nu, n));
    skeleton_->setAccelerations(vector_ = Eigen::Map<const Eigen::VectorXd>(nud, n));
    skeleton_->computeInverseDynamics();
    Eigen::Map<Eigen::VectorXd>(tau, n) = skeleton_->getForces();
  }
  void forward_dynamics(const double* q, const double* nu, const double* tau, double* nud) override {
    set_positions(q);
    const int n = velocity_dim();
    skeleton_->setVelocities(vector_ = Eigen::Map<const Eigen::VectorXd>(nu, n));
    skeleton_->setForces(vector_ = Eigen::Map<const Eigen::VectorXd>(tau, n));
    skeleton_->computeForwardDynamics();
    Eigen::Map<Eigen::VectorXd>(nud, n) = skeleton_->getAccelerations();
  }

 private:
  void set_positions(const double* q) {
    const int base = floating_ ? 6 : 0;
    for (int i = base; i < positions_.size(); ++i) positions_[i] = q[i - base];
    skeleton_->setPositions(positions_);
  }
  bool floating_;
  dart::dynamics::SkeletonPtr skeleton_;
  Eigen::VectorXd positions_, vector_;
};

// ---------------------------------------------------------------- KDL
// The chain of tests/peers/support/kdl_peer.cpp. Timed: ChainDynParam::JntToMass,
// ChainIdSolver_RNE::CartToJnt (no external wrenches), ChainFdSolver_RNE::CartToJnt.
KDL::Vector kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
class KdlEngine final : public BenchEngine {
 public:
  explicit KdlEngine(const peers::PeerRobot& robot)
      : n_(robot.joint_count()),
        chain_(peers::make_kdl_chain(robot)),
        mass_(chain_, kdl(robot.gravity)),
        inverse_(chain_, kdl(robot.gravity)),
        forward_(chain_, kdl(robot.gravity)),
        q_(n_), qd_(n_), qdd_(n_), tau_(n_), H_(n_),
        wrenches_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {}
  std::string name() const override { return "KDL"; }
  int velocity_dim() const override { return n_; }
  void mass_matrix(const double* q, double* H) override {
    for (int i = 0; i < n_; ++i) q_(i) = q[i];
    mass_.JntToMass(q_, H_);
    H[0] = H_(0, 0);
  }
  void inverse_dynamics(const double* q, const double* nu, const double* nud, double* tau) override {
    for (int i = 0; i < n_; ++i) q_(i) = q[i], qd_(i) = nu[i], qdd_(i) = nud[i];
    inverse_.CartToJnt(q_, qd_, qdd_, wrenches_, tau_);
    for (int i = 0; i < n_; ++i) tau[i] = tau_(i);
  }
  void forward_dynamics(const double* q, const double* nu, const double* tau, double* nud) override {
    for (int i = 0; i < n_; ++i) q_(i) = q[i], qd_(i) = nu[i], tau_(i) = tau[i];
    forward_.CartToJnt(q_, qd_, tau_, wrenches_, qdd_);
    for (int i = 0; i < n_; ++i) nud[i] = qdd_(i);
  }

 private:
  int n_;
  KDL::Chain chain_;
  KDL::ChainDynParam mass_;
  KDL::ChainIdSolver_RNE inverse_;
  KDL::ChainFdSolver_RNE forward_;
  KDL::JntArray q_, qd_, qdd_, tau_;
  KDL::JntSpaceInertiaMatrix H_;
  KDL::Wrenches wrenches_;
};

}  // namespace

std::unique_ptr<BenchEngine> make_mujoco_engine(const peers::PeerRobot& robot) { return std::make_unique<MujocoEngine>(robot); }
std::unique_ptr<BenchEngine> make_dart_engine(const peers::PeerRobot& robot) { return std::make_unique<DartEngine>(robot); }
std::unique_ptr<BenchEngine> make_kdl_engine(const peers::PeerRobot& robot) { return std::make_unique<KdlEngine>(robot); }

}  // namespace recoverdyn::bench
