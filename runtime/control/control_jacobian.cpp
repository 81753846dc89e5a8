#include "runtime/control/control_jacobian.hpp"

#include "runtime/control/stateful_controller.hpp"

#include <algorithm>
#include <cmath>

namespace recoverdyn::runtime {

void ControlJacobian::reset(int dof, int states) {
  dtau_dq = Matrix::Zero(dof, dof);
  dtau_dqd = Matrix::Zero(dof, dof);
  dtau_dz = Matrix::Zero(dof, states);
  dtau_dt = Vector::Zero(dof);
  dzdot_dq = Matrix::Zero(states, dof);
  dzdot_dqd = Matrix::Zero(states, dof);
  dzdot_dz = Matrix::Zero(states, states);
  dzdot_dt = Vector::Zero(states);
}

namespace {

constexpr double kRelativeStep = 6e-6;

double step_for(double value, double floor) { return kRelativeStep * std::max(std::abs(value), floor); }

}  // namespace

ControlResult differenced_control_jacobian(const Controller& controller, int dof, double t, const Vector& q,
                                           const Vector& qd, const Vector& z, ControlJacobian& J) {
  const auto* stateful = dynamic_cast<const StatefulController*>(&controller);
  const int states = stateful ? stateful->state_size() : 0;
  J.reset(dof, states);
  // One evaluation of the law: torque (resized to dof) and state derivative.
  auto evaluate = [&](double tt, const Vector& qq, const Vector& vv, const Vector& zz, Vector& tau, Vector& dz) {
    ControlResult status = stateful ? stateful->compute_with_state(tt, qq, vv, zz, tau) : controller.compute(tt, qq, vv, tau);
    if (tau.size() != dof) tau.conservativeResize(dof);
    if (stateful) stateful->state_derivative(tt, qq, vv, zz, dz);
    else dz.resize(0);
    return status;
  };
  Vector tau_plus, tau_minus, dz_plus, dz_minus;
  // Differences along one argument: `probe(sign)` evaluates the law at the argument moved by
  // sign * h; the quotients go to column k of the torque and state blocks.
  auto column = [&](double h, auto&& probe, auto& tau_block, auto& dz_block, Eigen::Index k) -> ControlResult {
    ControlResult plus = probe(+1.0, tau_plus, dz_plus);
    if (!plus.ok) return plus;
    ControlResult minus = probe(-1.0, tau_minus, dz_minus);
    if (!minus.ok) return minus;
    tau_block.col(k) = (tau_plus - tau_minus) / (2 * h);
    if (states > 0) dz_block.col(k) = (dz_plus - dz_minus) / (2 * h);
    return ControlResult::success();
  };
  // Working copies of the arguments; one entry of one of them moves at a time.
  Vector qq = q, vv = qd, zz = z;
  auto along = [&](Vector& moved, const Vector& at, Eigen::Index count, auto& tau_block, auto& dz_block) {
    for (Eigen::Index k = 0; k < count; ++k) {
      const double h = step_for(at[k], 1.0);
      ControlResult s = column(h, [&](double sign, Vector& tau, Vector& dz) {
        moved[k] = at[k] + sign * h;
        ControlResult r = evaluate(t, qq, vv, zz, tau, dz);
        moved[k] = at[k];
        return r;
      }, tau_block, dz_block, k);
      if (!s.ok) return s;
    }
    return ControlResult::success();
  };
  if (ControlResult s = along(qq, q, dof, J.dtau_dq, J.dzdot_dq); !s.ok) return s;
  if (ControlResult s = along(vv, qd, dof, J.dtau_dqd, J.dzdot_dqd); !s.ok) return s;
  if (ControlResult s = along(zz, z, states, J.dtau_dz, J.dzdot_dz); !s.ok) return s;
  const double ht = step_for(t, 1.0);
  Matrix dtau_dt(dof, 1), dzdot_dt(states, 1);
  ControlResult s = column(ht, [&](double sign, Vector& tau, Vector& dz) {
    return evaluate(t + sign * ht, q, qd, z, tau, dz);
  }, dtau_dt, dzdot_dt, 0);
  if (!s.ok) return s;
  J.dtau_dt = dtau_dt.col(0);
  J.dzdot_dt = dzdot_dt.col(0);
  return ControlResult::success();
}

ControlResult Controller::jacobian(double t, const Vector& q, const Vector& qd, const Vector& z, ControlJacobian& J) const {
  return differenced_control_jacobian(*this, static_cast<int>(q.size()), t, q, qd, z, J);
}

}  // namespace recoverdyn::runtime
