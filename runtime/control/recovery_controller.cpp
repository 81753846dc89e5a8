#include "runtime/control/recovery_controller.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace recoverdyn::runtime {

RecoveryController::RecoveryController(const RobotModel& model, RecoveryGains gains)
    : model_(model), gains_(std::move(gains)) {
  const int n = model_.dof(), i = gains_.failed_joint, j = gains_.sacrificed_joint;
  if (i < 0 || i >= n || j < 0 || j >= n) throw std::invalid_argument("recovery law: joint index out of range");
  if (i == j) throw std::invalid_argument("recovery law: the sacrificed joint must differ from the failed one");
  for (int m = 0; m < n; ++m) {
    if (m != j) z_.push_back(m);
    if (m != i) rows_.push_back(m);
  }
  const auto nz = static_cast<Eigen::Index>(z_.size());
  if (gains_.kp.size() != nz || gains_.kd.size() != nz || gains_.z_set_point.size() != nz)
    throw std::invalid_argument("recovery law: gains and set points need one entry per z coordinate");
  kernel_ = model_.recovery_kernel(i, j);
}

std::string RecoveryController::description() const {
  const auto& names = model_.coordinate_names();
  std::string z;
  for (std::size_t k = 0; k < z_.size(); ++k)
    z += fmt::format("{}{} -> {:.6g}", k ? ", " : "", names[z_[k]], gains_.z_set_point[static_cast<Eigen::Index>(k)]);
  return fmt::format("failure recovery (paper 1 eq. 12): failed {}, sacrificed {}, z = ({})",
                     names[gains_.failed_joint], names[gains_.sacrificed_joint], z);
}

ControlResult RecoveryController::singular_result(const Vector& q) const {
  const int i = gains_.failed_joint, j = gains_.sacrificed_joint;
  const Matrix H = model_.mass_matrix(q);
  return ControlResult::singular(fmt::format(
      "recovery law singular: the coupling h_{}{} = {:.3e} between failed joint {} and sacrificed joint {} "
      "is below {:.1e} sqrt(h_ii h_jj) (eq. 9 divides by it)",
      i + 1, j + 1, H(i, j), model_.coordinate_names()[i], model_.coordinate_names()[j], gains_.singular_threshold));
}

ControlResult RecoveryController::compute(double, const Vector& q, const Vector& qd, Vector& tau) const {
  if (kernel_) {
    const KernelStatus status = model_.failure_recovery_torque(*kernel_, q, qd, gains_.z_set_point, gains_.kp, gains_.kd,
                                                               gains_.singular_threshold, tau);
    return status == KernelStatus::ok ? ControlResult::success() : singular_result(q);
  }
  const int i = gains_.failed_joint, j = gains_.sacrificed_joint;
  Matrix H;
  Vector bg;  // C qd + g
  model_.dynamics(q, qd, H, bg);
  if (recovery_law_singular(H(i, j), H(i, i), H(j, j), gains_.singular_threshold)) return singular_result(q);
  const auto nz = static_cast<Eigen::Index>(z_.size());
  Vector z_error(nz), z_rate(nz);
  for (Eigen::Index k = 0; k < nz; ++k) {
    z_error[k] = gains_.z_set_point[k] - q[z_[static_cast<std::size_t>(k)]];
    z_rate[k] = qd[z_[static_cast<std::size_t>(k)]];
  }
  // Commanded z acceleration (eq. 12 makes the closed loop exactly this).
  const Vector zdd = gains_.kp.cwiseProduct(z_error) - gains_.kd.cwiseProduct(z_rate);
  const double hij = H(i, j);
  tau = Vector::Zero(model_.dof());
  for (std::size_t rr = 0; rr < rows_.size(); ++rr) {
    const int r = rows_[rr];
    const double ratio = H(r, j) / hij;
    double value = bg[r] - ratio * bg[i];  // C~_r
    for (Eigen::Index k = 0; k < nz; ++k) {
      const int m = z_[static_cast<std::size_t>(k)];
      value += (H(r, m) - ratio * H(i, m)) * zdd[k];  // H~_rm zdd_m
    }
    tau[r] = value;
  }
  return ControlResult::success();
}

}  // namespace recoverdyn::runtime
