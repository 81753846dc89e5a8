#include "runtime/trajectory/link_reference.hpp"

#include "runtime/setup_error.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace recoverdyn::runtime {

namespace {

Eigen::Matrix2d rotation(double theta) {
  Eigen::Matrix2d R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R;
}

}  // namespace

std::string QuinticLinkReference::description() const {
  return fmt::format("quintic joint motion over {:.6g} s from t = {:.6g} s", motion_.profile.duration,
                     motion_.profile.start_time);
}

ControlResult QuinticLinkReference::sample(double t, const Vector&, LinkReferenceSample& out) const {
  motion_.evaluate(t, out.q, out.qd, out.qdd);
  out.ee_desired.reset();
  return ControlResult::success();
}

FreeFloatingPathReference::FreeFloatingPathReference(const RobotModel& model, CirclePath path, double theta0,
                                                     double path_gain, double singular_threshold)
    : model_(model), path_(std::move(path)), theta0_(theta0), gain_(path_gain), threshold_(singular_threshold) {
  if (!model.free_floating() || !model.planar())
    throw SetupError("Cartesian path following needs a planar free-floating robot (paper 2 Example 2)");
  links_ = model.flexible() ? model.motor_count() : model.dof();
  first_link_ = model.flexible() ? model.first_link_coordinate() : 0;
  if (links_ < 2) throw SetupError("Cartesian path following in the plane needs at least two joints");
}

std::string FreeFloatingPathReference::description() const {
  return fmt::format("end-effector circle, centre ({:.6g}, {:.6g}) m, radius {:.6g} m, {:.6g} revolution(s) in {:.6g} s",
                     path_.centre[0], path_.centre[1], path_.radius, path_.revolutions, path_.profile.duration);
}

int FreeFloatingPathReference::state_size() const { return links_ + 1; }

Vector FreeFloatingPathReference::rigid_configuration(const Vector& q_links) const {
  Vector full = Vector::Zero(model_.dof());
  for (int k = 0; k < links_; ++k) {
    full[first_link_ + k] = q_links[k];
    if (model_.flexible()) full[model_.first_motor_coordinate() + k] = q_links[k];
  }
  return full;
}

Eigen::Vector2d FreeFloatingPathReference::end_effector(const Vector& q, double theta0) const {
  const Eigen::Vector3d p = model_.end_effector(q) + model_.base_cm_from_system_cm(q);
  return rotation(theta0) * p.head<2>();
}

Vector FreeFloatingPathReference::initial_state(const Vector& q0) const {
  Vector z(links_ + 1);
  z.head(links_) = q0.segment(first_link_, links_);
  z[links_] = theta0_;
  return z;
}

bool FreeFloatingPathReference::rates(double t, const Vector& z, Vector& qd_links, double& theta0_dot,
                                      std::string* why) const {
  const Vector q_links = z.head(links_);
  const double theta0 = z[links_];
  const Vector full = rigid_configuration(q_links);
  const Matrix Jstar = model_.generalized_jacobian(full);
  Eigen::MatrixXd J(2, links_);
  for (int k = 0; k < links_; ++k) {
    Eigen::Vector2d column = Jstar.block(0, first_link_ + k, 2, 1);
    if (model_.flexible()) column += Jstar.block(0, model_.first_motor_coordinate() + k, 2, 1);
    J.col(k) = rotation(theta0) * column;  // inertial components
  }
  Eigen::Vector2d x, v, a;
  path_.evaluate(t, x, v, a);
  const Eigen::Vector2d command = v + gain_ * (x - end_effector(full, theta0));
  // Scale-free distance from a dynamic singularity: |sin| of the angle between the rows of J
  // (|det J| / (|row 1| |row 2|) for two joints).
  const Eigen::Matrix2d gram = J * J.transpose();
  const double measure = std::sqrt(std::max(0.0, gram.determinant())) /
                         std::max(1e-300, J.row(0).norm() * J.row(1).norm());
  if (!(measure > threshold_)) {
    if (why)
      *why = fmt::format("dynamic singularity on the path: the generalized Jacobian is rank deficient "
                         "(|sin| between its rows {:.3g} <= {:.3g})", measure, threshold_);
    return false;
  }
  qd_links = J.transpose() * gram.ldlt().solve(command);  // least norm (exact for two joints)
  Vector rates_full = rigid_configuration(qd_links);
  theta0_dot = model_.base_velocity(full, rates_full).angular[0];
  return true;
}

ControlResult FreeFloatingPathReference::sample(double t, const Vector& z, LinkReferenceSample& out) const {
  std::string why;
  double w = 0;
  if (!rates(t, z, out.qd, w, &why)) return ControlResult::singular(why);
  out.q = z.head(links_);
  // qdd_d: central difference of qd_d along the reference ODE.
  const double h = 1e-4;
  Vector dz(links_ + 1);
  dz.head(links_) = out.qd;
  dz[links_] = w;
  Vector plus, minus;
  double w_plus = 0, w_minus = 0;
  if (!rates(t + h, z + h * dz, plus, w_plus, &why) || !rates(t - h, z - h * dz, minus, w_minus, &why))
    return ControlResult::singular(why);
  out.qdd = (plus - minus) / (2 * h);
  out.ee_desired = path_.point(t);
  return ControlResult::success();
}

void FreeFloatingPathReference::state_derivative(double t, const Vector& z, Vector& dz) const {
  Vector qd;
  double w = 0;
  dz = Vector::Zero(links_ + 1);
  if (!rates(t, z, qd, w, nullptr)) return;  // compute() has reported the singularity already
  dz.head(links_) = qd;
  dz[links_] = w;
}

Vector FreeFloatingPathReference::start_configuration(const Vector& q_guess) const {
  Vector q = q_guess.segment(first_link_, links_);
  const Eigen::Vector2d target = path_.point(path_.profile.start_time - 1.0);  // the start point (s = 0)
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector2d residual = end_effector(rigid_configuration(q), theta0_) - target;
    if (residual.norm() < 1e-12 * (1.0 + target.norm())) return rigid_configuration(q);
    Eigen::MatrixXd J(2, links_);
    for (int k = 0; k < links_; ++k) {
      const double h = 1e-7;
      Vector plus = q, minus = q;
      plus[k] += h;
      minus[k] -= h;
      J.col(k) = (end_effector(rigid_configuration(plus), theta0_) - end_effector(rigid_configuration(minus), theta0_)) / (2 * h);
    }
    const Eigen::Matrix2d gram = J * J.transpose();
    if (std::abs(gram.determinant()) < 1e-20 * (1.0 + gram.squaredNorm()))
      throw std::runtime_error("path start: the arm is at a kinematic singularity; give another initial guess");
    q -= J.transpose() * gram.ldlt().solve(residual);
  }
  throw std::runtime_error("path start: Newton's method did not put the end effector on the path's start point "
                           "(is it within reach at this base attitude?)");
}

}  // namespace recoverdyn::runtime
