#include "tests/peers/support/agreement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace recoverdyn::peers {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Sampler {
  std::mt19937_64 rng;
  explicit Sampler(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  VectorXd uniform_vector(int n, double bound) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uniform(-bound, bound);
    return v;
  }
  BasePose pose() {
    std::normal_distribution<double> normal;
    Eigen::Quaterniond quat(normal(rng), normal(rng), normal(rng), normal(rng));
    BasePose p;
    p.rotation = quat.normalized().toRotationMatrix();
    p.position = uniform_vector(3, 1.0);
    return p;
  }
};

constexpr double angle_bound = M_PI;
constexpr double rate_bound = 2.0;       // rad/s
constexpr double base_rate_bound = 0.5;  // m/s, rad/s

MatrixXd to_matrix(const std::vector<std::vector<double>>& rows) {
  MatrixXd m(rows.size(), rows.empty() ? 0 : rows[0].size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j) m(i, j) = rows[i][j];
  return m;
}

VectorXd to_vector(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), v.size()); }

std::vector<double> to_std(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// Block-diagonal (6 + N) square matrix: `base` on the base twist, `joint` * identity on the joints.
// nu_peer = T nu is full_map(base map, 1); its time derivative is full_map(base map rate, 0).
MatrixXd full_map(const Matrix6d& base, int joints, double joint) {
  MatrixXd t = MatrixXd::Zero(6 + joints, 6 + joints);
  t.topLeftCorner<6, 6>() = base;
  t.bottomRightCorner(joints, joints).diagonal().setConstant(joint);
  return t;
}

// The generated kernels' H and bias (+ gravity) at the evaluator's inputs.
struct KernelValues {
  MatrixXd H;
  VectorXd bias;
};
KernelValues evaluate_kernels(const runtime::KernelTable& k, const VectorXd& q, const VectorXd& qd) {
  const int n = k.dof;
  if (q.size() != n) throw std::invalid_argument(fmt::format("kernel dof {} != {}", n, q.size()));
  std::vector<double> h(n * n), b(n), g(n, 0.0);
  k.mass_matrix(q.data(), h.data(), nullptr);
  k.bias(q.data(), qd.data(), b.data(), nullptr);
  if (k.gravity) k.gravity(q.data(), g.data(), nullptr);
  KernelValues out;
  out.H = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(h.data(), n, n);
  out.bias = to_vector(b) + to_vector(g);
  return out;
}

}  // namespace

double relative_error(const MatrixXd& a, const MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    throw std::invalid_argument(fmt::format("shape {}x{} vs {}x{}", a.rows(), a.cols(), b.rows(), b.cols()));
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  if (scale == 0) return diff == 0 ? 0 : INFINITY;
  return diff / scale;
}

std::string AgreementReport::summary() const {
  std::string s = fmt::format("{} vs {} ({} states): H {:.2e}, bias {:.2e}", robot, peer, states, mass_matrix_error,
                              bias_error);
  if (momentum_residual >= 0) s += fmt::format(", zero-momentum residual {:.2e}", momentum_residual);
  if (kernel_mass_matrix_error >= 0)
    s += fmt::format("; generated kernels: H {:.2e}, bias {:.2e}", kernel_mass_matrix_error, kernel_bias_error);
  return s;
}

AgreementReport compare_with_peer(const ReferenceRobot& robot, PeerEngine& peer, int states, unsigned seed) {
  const PeerRobot& model = robot.peer_model();
  const int n = model.joint_count();
  const bool planar = model.planar;
  AgreementReport report;
  report.robot = model.name;
  report.peer = peer.name();
  report.states = states;
  if (robot.kernels()) report.kernel_mass_matrix_error = report.kernel_bias_error = 0;
  auto record_kernels = [&](const VectorXd& q_in, const VectorXd& qd_in, const MatrixXd& H, const VectorXd& bias) {
    if (!robot.kernels()) return;
    KernelValues k = evaluate_kernels(*robot.kernels(), q_in, qd_in);
    report.kernel_mass_matrix_error = std::max(report.kernel_mass_matrix_error, relative_error(k.H, H));
    report.kernel_bias_error = std::max(report.kernel_bias_error, relative_error(k.bias, bias));
  };
  Sampler sample(seed);
  for (int s = 0; s < states; ++s) {
    const VectorXd q = sample.uniform_vector(n, angle_bound);
    const VectorXd qd = sample.uniform_vector(n, rate_bound);
    switch (model.base_mode) {
      case BaseMode::fixed: {
        if (peer.velocity_dim() != n) throw std::logic_error("peer is not a fixed-base model");
        NumericDynamics rd = robot.evaluator().evaluate(to_std(q), to_std(qd));
        VectorXd rd_bias = to_vector(rd.bias);
        if (rd.gravity) rd_bias += to_vector(*rd.gravity);
        peer.set_state(BasePose{}, q, qd);
        const MatrixXd M = peer.mass_matrix();
        const VectorXd c = peer.bias();
        report.mass_matrix_error = std::max(report.mass_matrix_error, relative_error(to_matrix(rd.H), M));
        report.bias_error = std::max(report.bias_error, relative_error(rd_bias, c));
        record_kernels(q, qd, M, c);
        break;
      }
      case BaseMode::free_floating: {
        if (peer.velocity_dim() != 6 + n) throw std::logic_error("peer has no free-joint base");
        NumericDynamics rd = robot.evaluator().evaluate(to_std(q), to_std(qd));
        // recoverdyn's zero-momentum base twist (base frame; planar: w along z, v in x-y).
        Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
        const auto& wa = *rd.base_angular_velocity;
        const auto& va = *rd.base_linear_velocity;
        if (planar) {
          w.z() = wa.at(0);
          v.head<2>() << va.at(0), va.at(1);
        } else {
          w << wa.at(0), wa.at(1), wa.at(2);
          v << va.at(0), va.at(1), va.at(2);
        }
        // H* is invariant under base motions, so any base pose must give the same answer.
        const BasePose pose = sample.pose();
        Eigen::Matrix<double, 6, 1> twist;
        twist << v, w;
        VectorXd nu(6 + n);
        nu << peer.base_velocity_map(pose) * twist, qd;
        peer.set_state(pose, q, nu);
        const MatrixXd M = peer.mass_matrix();
        const VectorXd c = peer.bias();
        // Schur complement in the peer's own base coordinates (its value does not depend on them).
        const MatrixXd Mbb = M.topLeftCorner(6, 6), Mbq = M.topRightCorner(6, n), Mqq = M.bottomRightCorner(n, n);
        const Eigen::LDLT<MatrixXd> base_block(Mbb);
        const MatrixXd reduced_H = Mqq - Mbq.transpose() * base_block.solve(Mbq);
        const VectorXd reduced_bias = c.tail(n) - Mbq.transpose() * base_block.solve(c.head(6));
        report.mass_matrix_error = std::max(report.mass_matrix_error, relative_error(to_matrix(rd.H), reduced_H));
        report.bias_error = std::max(report.bias_error, relative_error(to_vector(rd.bias), reduced_bias));
        // The base rows of M nu are the system's linear and angular momentum (in the peer's
        // base coordinates): zero iff recoverdyn's base twist is the zero-momentum one.
        const VectorXd joint_momentum = Mbq * qd;
        const VectorXd momentum = Mbb * nu.head(6) + joint_momentum;
        report.momentum_residual =
            std::max(report.momentum_residual, momentum.cwiseAbs().maxCoeff() / joint_momentum.cwiseAbs().maxCoeff());
        record_kernels(q, qd, reduced_H, reduced_bias);
        break;
      }
      case BaseMode::floating: {
        if (planar) throw std::logic_error("planar floating bases are not cross-validated (world-frame base coordinates)");
        if (peer.velocity_dim() != 6 + n) throw std::logic_error("peer has no free-joint base");
        const Eigen::VectorXd twist = sample.uniform_vector(6, base_rate_bound);  // v then w, base frame
        VectorXd q_full(6 + n), nu(6 + n);
        q_full << VectorXd::Zero(6), q;  // quasi-velocity base: no coordinates behind the twist
        nu << twist, qd;
        NumericDynamics rd = robot.evaluator().evaluate(to_std(q_full), to_std(nu));
        const BasePose pose = sample.pose();
        const MatrixXd T = full_map(peer.base_velocity_map(pose), n, 1);
        const MatrixXd T_rate = full_map(peer.base_velocity_map_rate(pose, twist.tail<3>()), n, 0);
        peer.set_state(pose, q, T * nu);
        const MatrixXd M = peer.mass_matrix();
        const VectorXd c = peer.bias();
        const MatrixXd H = T.transpose() * M * T;
        const VectorXd bias = T.transpose() * (c + M * (T_rate * nu));
        report.mass_matrix_error = std::max(report.mass_matrix_error, relative_error(to_matrix(rd.H), H));
        report.bias_error = std::max(report.bias_error, relative_error(to_vector(rd.bias), bias));
        record_kernels(q_full, nu, H, bias);
        break;
      }
      default:  // other base modes (e.g. attitude-controlled) have no peer counterpart here
        throw std::logic_error(std::string("base mode ") + to_string(model.base_mode) + " is not cross-validated");
    }
  }
  return report;
}

}  // namespace recoverdyn::peers
