#include "tests/peers/support/mujoco_peer.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace recoverdyn::peers {

namespace {

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values) s += fmt::format("{}{:.17g}", s.empty() ? "" : " ", v);
  return s;
}

// Principal axes computed here (Eigen's self-adjoint solver is accurate to rounding) and given
// as quat + diaginertia: MuJoCo's own diagonalization of `fullinertia` (an iterative eig3 with
// a loose stopping tolerance) perturbs the tensor at the 1e-10 level, which would mask the
// agreement this suite measures.
std::string inertial(const PeerBody& b) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(b.inertia);
  Eigen::Matrix3d axes = principal.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  Eigen::Quaterniond q(axes);
  q.normalize();
  const Eigen::Vector3d& moments = principal.eigenvalues();
  return fmt::format("<inertial pos=\"{}\" quat=\"{}\" mass=\"{:.17g}\" diaginertia=\"{}\"/>",
                     numbers({b.com.x(), b.com.y(), b.com.z()}), numbers({q.w(), q.x(), q.y(), q.z()}), b.mass,
                     numbers({moments.x(), moments.y(), moments.z()}));
}

std::string frame(const Eigen::Isometry3d& t) {
  Eigen::Quaterniond q(t.linear());
  q.normalize();
  const Eigen::Vector3d p = t.translation();
  return fmt::format("pos=\"{}\" quat=\"{}\"", numbers({p.x(), p.y(), p.z()}), numbers({q.w(), q.x(), q.y(), q.z()}));
}

class MujocoPeer final : public PeerEngine {
 public:
  explicit MujocoPeer(const PeerRobot& robot) : floating_(robot.moving_base()), joints_(robot.joint_count()) {
    // mj_loadXML reads files; a unique temporary name keeps parallel test runs apart.
    const std::string xml = mujoco_mjcf(robot);
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 fmt::format("recoverdyn_peer_{}_{}_{}.xml", robot.name, ::getpid(), std::random_device{}());
    {
      std::ofstream out(path);
      out << xml;
      if (!out) throw std::runtime_error("cannot write " + path.string());
    }
    char error[1024] = "";
    model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    std::filesystem::remove(path);
    if (!model_) throw std::runtime_error(std::string("MuJoCo rejected the model: ") + error + "\n" + xml);
    data_ = mj_makeData(model_);
    if (model_->nv != velocity_dim()) throw std::logic_error("MuJoCo model has an unexpected number of dofs");
    // MuJoCo numbers the dofs depth-first through the body tree; recoverdyn lists the links
    // parents first. The same for a chain, not for a tree: the engine's index of every joint.
    const int base_dofs = floating_ ? 6 : 0;
    for (int i = 0; i < base_dofs; ++i) dof_.push_back(i);
    for (const PeerLink& link : robot.links) {
      const int id = mj_name2id(model_, mjOBJ_JOINT, link.joint_name.c_str());
      if (id < 0) throw std::logic_error("MuJoCo model has no joint " + link.joint_name);
      qpos_.push_back(model_->jnt_qposadr[id]);
      dof_.push_back(model_->jnt_dofadr[id]);
    }
  }
  ~MujocoPeer() override {
    if (data_) mj_deleteData(data_);
    if (model_) mj_deleteModel(model_);
  }
  MujocoPeer(const MujocoPeer&) = delete;
  MujocoPeer& operator=(const MujocoPeer&) = delete;

  std::string name() const override { return "MuJoCo"; }
  int velocity_dim() const override { return (floating_ ? 6 : 0) + joints_; }

  void set_state(const BasePose& base, const Eigen::VectorXd& q, const Eigen::VectorXd& nu) override {
    int p = 0;
    if (floating_) {
      Eigen::Quaterniond quat(base.rotation);
      quat.normalize();
      const double pose[7] = {base.position.x(), base.position.y(), base.position.z(), quat.w(), quat.x(), quat.y(), quat.z()};
      for (double v : pose) data_->qpos[p++] = v;
    }
    for (int i = 0; i < joints_; ++i) data_->qpos[qpos_[i]] = q[i];
    for (int i = 0; i < velocity_dim(); ++i) data_->qvel[dof_[i]] = nu[i];
    // Position stage (CRBA -> qM) and velocity stage (RNE without acceleration -> qfrc_bias).
    mj_forward(model_, data_);
  }

  Eigen::MatrixXd mass_matrix() override {
    const int n = model_->nv;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(n, n);
    mj_fullM(model_, M.data(), data_->qM);
    Eigen::MatrixXd out(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) out(i, j) = M(dof_[i], dof_[j]);
    return out;
  }
  Eigen::VectorXd bias() override {
    Eigen::VectorXd out(model_->nv);
    for (int i = 0; i < model_->nv; ++i) out[i] = data_->qfrc_bias[dof_[i]];
    return out;
  }

  // [R v; w]: linear part in the world frame, angular part in the body frame.
  Matrix6d base_velocity_map(const BasePose& base) const override {
    Matrix6d t = Matrix6d::Identity();
    t.topLeftCorner<3, 3>() = base.rotation;
    return t;
  }
  // d/dt (R v) = R v' + R [w]x v.
  Matrix6d base_velocity_map_rate(const BasePose& base, const Eigen::Vector3d& w) const override {
    Eigen::Matrix3d w_cross;
    w_cross << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    Matrix6d t = Matrix6d::Zero();
    t.topLeftCorner<3, 3>() = base.rotation * w_cross;
    return t;
  }

 private:
  bool floating_;
  int joints_;
  std::vector<int> qpos_, dof_;  // MuJoCo's qpos address of link k's joint; dof of velocity i
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

// The bodies of the links mounted on `parent` (-1: the base), each with its subtree nested in it.
std::string link_bodies(const PeerRobot& robot, int parent, const std::string& indent) {
  std::string xml;
  for (std::size_t k = 0; k < robot.links.size(); ++k) {
    if (robot.parent(k) != parent) continue;
    const PeerLink& link = robot.links[k];
    xml += indent + fmt::format("<body name=\"{}\" {}>\n", link.body_name, frame(link.placement));
    // A slide joint moves the body frame along the axis: placement * Trans(q a), as a hinge
    // gives placement * Rot(a, q). No range is given: the states sampled are not limited.
    xml += indent + fmt::format("  <joint name=\"{}\" type=\"{}\" pos=\"0 0 0\" axis=\"{}\"/>\n", link.joint_name,
                                link.prismatic ? "slide" : "hinge", numbers({link.axis.x(), link.axis.y(), link.axis.z()}));
    xml += indent + "  " + inertial(link.body) + "\n";
    xml += link_bodies(robot, static_cast<int>(k), indent + "  ");
    xml += indent + "</body>\n";
  }
  return xml;
}

}  // namespace

std::string mujoco_mjcf(const PeerRobot& robot) {
  std::string xml = fmt::format("<mujoco model=\"{}\">\n", robot.name);
  // Radians; inertias exactly as written (never from geoms, which there are none of).
  xml += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  xml += fmt::format("  <option gravity=\"{}\"/>\n", numbers({robot.gravity.x(), robot.gravity.y(), robot.gravity.z()}));
  xml += "  <worldbody>\n";
  std::string indent = "    ";
  if (robot.moving_base()) {
    xml += indent + "<body name=\"base\" pos=\"0 0 0\">\n";
    xml += indent + "  <freejoint name=\"base\"/>\n";
    xml += indent + "  " + inertial(robot.base) + "\n";
    xml += link_bodies(robot, -1, indent + "  ");
    xml += indent + "</body>\n";
  } else {
    xml += link_bodies(robot, -1, indent);
  }
  xml += "  </worldbody>\n</mujoco>\n";
  return xml;
}

std::unique_ptr<PeerEngine> make_mujoco_peer(const PeerRobot& robot) { return std::make_unique<MujocoPeer>(robot); }

}  // namespace recoverdyn::peers
