// The exact Jacobian of the closed loop the simulator integrates (simulator.hpp), for the stiff
// integrators' Newton matrices and for the closed-loop linearization. x = (q, qd, attitude, W, z):
//   q rows         d qdot/d qd = I
//   qd rows        qdd = FD(q, qd, S T(t, q, qd, z)): by the chain rule
//                    d qdd/d(q, qd) = dFD/d(q, qd) + dFD/dtau S dT/d(q, qd),
//                    d qdd/d(z, t)  = dFD/dtau S dT/d(z, t),
//                  the robot's partials from RobotModel::forward_dynamics_derivatives (the emitted
//                  kernels, dFD/dtau = H^-1), the law's from Controller::jacobian; S zeroes the
//                  failed joints' torques (paper 1 eq. 2)
//   attitude rows  planar theta0_dot = w0(q, qd), spatial qdot = 1/2 q (x) (0, w0) + pull q: in
//                  the quaternion exactly, in (q, qd) through w0, whose partials are central
//                  differences of the base_velocity kernel (the momentum map, cheap next to FD)
//   W row          Wdot = tau.qd - D(qd).qd: qd^T S dT/dx, plus tau - d(D.qd)/dqd in the rates
//                  (the damper forces differenced: linear in qd for paper 2's drives, eq. 16b)
//   z rows         the law's d zdot/dx.
// Nothing depends on the attitude or W but themselves, so their columns are zero elsewhere.
#include "runtime/simulation/simulation_stop.hpp"
#include "runtime/simulation/simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace recoverdyn::runtime {

namespace {

constexpr double kRelativeStep = 6e-6;

// Central differences of a vector function of one vector, column k for entry k.
template <class Function>
Matrix differenced(const Vector& x, int rows, const Function& f) {
  Matrix d(rows, x.size());
  Vector probe = x;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = kRelativeStep * std::max(std::abs(x[k]), 1e-2);
    probe[k] = x[k] + h;
    const Vector plus = f(probe);
    probe[k] = x[k] - h;
    const Vector minus = f(probe);
    probe[k] = x[k];
    d.col(k) = (plus - minus) / (2 * h);
  }
  return d;
}

}  // namespace

void Simulator::jacobian(const OdeState& x, double t, Matrix& J, OdeState& dfdt) const {
  const int n = model_.dof(), m = controller_states_;
  const auto size = static_cast<Eigen::Index>(state_size());
  const Eigen::Map<const Vector> q(x.data(), n), qd(x.data() + n, n);
  const Vector z = controller_state(x);
  J = Matrix::Zero(size, size);
  Vector ft = Vector::Zero(size);

  Vector tau;
  ControlResult status = applied_torque(t, q, qd, z, tau);
  if (!status.ok) throw SimulationStop{fmt::format("t = {:.6g} s: {}", t, status.message)};
  ControlJacobian K;
  status = stateful_ ? stateful_->jacobian(t, q, qd, z, K) : controller_.jacobian(t, q, qd, z, K);
  if (!status.ok) throw SimulationStop{fmt::format("t = {:.6g} s: {}", t, status.message)};
  for (int i : setup_.failed_joints) {
    K.dtau_dq.row(i).setZero();
    K.dtau_dqd.row(i).setZero();
    K.dtau_dz.row(i).setZero();
    K.dtau_dt[i] = 0.0;
  }
  const std::optional<ForwardDynamicsDerivatives> fd = model_.forward_dynamics_derivatives(q, qd, tau);
  if (!fd || !fd->qdd.allFinite())
    throw SimulationStop{fmt::format("t = {:.6g} s: the mass matrix is singular (no forward dynamics)", t)};

  const Eigen::Index a = 2 * n, w = a + attitude_size_, zo = static_cast<Eigen::Index>(controller_offset());
  J.block(0, n, n, n).setIdentity();
  J.block(n, 0, n, n) = fd->dqdd_dq + fd->dqdd_dtau * K.dtau_dq;
  J.block(n, n, n, n) = fd->dqdd_dqd + fd->dqdd_dtau * K.dtau_dqd;
  J.block(n, zo, n, m) = fd->dqdd_dtau * K.dtau_dz;
  ft.segment(n, n) = fd->dqdd_dtau * K.dtau_dt;

  if (attitude_ != Attitude::none) {
    const Vector q0 = q, qd0 = qd;
    auto omega = [&](const Vector& qq, const Vector& vv) {
      const Eigen::Vector3d v = model_.base_velocity(qq, vv).angular;
      return Vector(v);
    };
    const Matrix dw_dq = differenced(q0, 3, [&](const Vector& qq) { return omega(qq, qd0); });
    const Matrix dw_dqd = differenced(qd0, 3, [&](const Vector& vv) { return omega(q0, vv); });
    if (attitude_ == Attitude::planar_angle) {
      J.block(a, 0, 1, n) = dw_dq.row(0);
      J.block(a, n, 1, n) = dw_dqd.row(0);
    } else {
      // f = 1/2 E(quat) w + pull(quat) quat, E the 4 x 3 map of quaternion_derivative.
      const double qw = x[static_cast<std::size_t>(a)], qx = x[static_cast<std::size_t>(a + 1)],
                   qy = x[static_cast<std::size_t>(a + 2)], qz = x[static_cast<std::size_t>(a + 3)];
      const Eigen::Vector3d wv = omega(q0, qd0);
      Eigen::Matrix<double, 4, 3> E;
      E << -qx, -qy, -qz, qw, -qz, qy, qz, qw, -qx, -qy, qx, qw;
      J.block(a, 0, 4, n) = 0.5 * E * dw_dq;
      J.block(a, n, 4, n) = 0.5 * E * dw_dqd;
      // d(1/2 E w)/d quat: the 4 x 4 matrix of right multiplication by (0, w).
      Eigen::Matrix4d Omega;
      Omega << 0, -wv[0], -wv[1], -wv[2], wv[0], 0, wv[2], -wv[1], wv[1], -wv[2], 0, wv[0], wv[2], wv[1], -wv[0], 0;
      const Eigen::Vector4d quat(qw, qx, qy, qz);
      const double lambda = setup_.quaternion_stabilization;
      const double pull = 0.5 * lambda * (1.0 - quat.squaredNorm());
      J.block(a, a, 4, 4) = 0.5 * Omega + pull * Eigen::Matrix4d::Identity() - lambda * quat * quat.transpose();
    }
  }

  // W row.
  J.block(w, 0, 1, n) = qd.transpose() * K.dtau_dq;
  J.block(w, n, 1, n) = qd.transpose() * K.dtau_dqd + tau.transpose();
  if (model_.motor_count() > 0) {
    const Vector v0 = qd;
    const Matrix dissipation = differenced(v0, 1, [&](const Vector& vv) {
      return Vector::Constant(1, model_.damping_force(vv).dot(vv));
    });
    J.block(w, n, 1, n) -= dissipation;
  }
  J.block(w, zo, 1, m) = qd.transpose() * K.dtau_dz;
  ft[w] = qd.dot(K.dtau_dt);

  if (m > 0) {
    J.block(zo, 0, m, n) = K.dzdot_dq;
    J.block(zo, n, m, n) = K.dzdot_dqd;
    J.block(zo, zo, m, m) = K.dzdot_dz;
    ft.segment(zo, m) = K.dzdot_dt;
  }
  dfdt.assign(ft.data(), ft.data() + ft.size());
}

void Simulator::closed_loop_jacobian(const OdeState& x, double t, Matrix& J, OdeState& dfdt) const {
  try {
    jacobian(x, t, J, dfdt);
  } catch (const SimulationStop& stop) {
    throw std::runtime_error(stop.reason);
  }
}

}  // namespace recoverdyn::runtime
