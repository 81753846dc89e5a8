#include "runtime/control/feedback_linearization_controller.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace recoverdyn::runtime {

FeedbackLinearizationController::FeedbackLinearizationController(const RobotModel& model,
                                                                 FeedbackLinearizationGains gains,
                                                                 std::shared_ptr<const LinkReference> reference)
    : model_(model), gains_(std::move(gains)), reference_(std::move(reference)) {
  if (!model.flexible())
    throw std::invalid_argument("the feedback linearization of paper 2 eq. (45) needs motors on the joints");
  if (model.first_link_coordinate() != 0)
    throw std::invalid_argument("the feedback linearization of eq. (45) needs coordinates [q, theta_m] only "
                                "(a fixed or free-floating base)");
  links_ = model.motor_count();
  first_link_ = model.first_link_coordinate();
  first_motor_ = model.first_motor_coordinate();
  if (gains_.kp.size() != links_ || gains_.kd.size() != links_ || gains_.ki.size() != links_)
    throw std::invalid_argument(fmt::format("eq. (45) needs {} gains of each kind", links_));
  if (!reference_) throw std::invalid_argument("eq. (45) needs a reference motion");
  const Matrix N = model.motor_input();
  motor_rows_inverse_ = N.block(first_motor_, 0, links_, links_).inverse();
}

std::string FeedbackLinearizationController::description() const {
  return "static feedback linearization with integral action (paper 2 eq. 45), " + reference_->description();
}

int FeedbackLinearizationController::state_size() const { return links_ + reference_->state_size(); }

Vector FeedbackLinearizationController::initial_state(const Vector& q0, const Vector&) const {
  Vector z = Vector::Zero(state_size());
  z.tail(reference_->state_size()) = reference_->initial_state(q0);
  return z;
}

std::optional<FeedbackLinearizationController::Decoupling> FeedbackLinearizationController::decoupling(
    const Vector& q, const Vector& qd) const {
  Matrix H;
  Vector h;  // C qd + g + spring + damping forces
  model_.dynamics(q, qd, H, h);
  const Matrix Hqq = H.block(first_link_, first_link_, links_, links_);
  const Matrix Hqm = H.block(first_link_, first_motor_, links_, links_);
  const Matrix Hmm = H.block(first_motor_, first_motor_, links_, links_);
  const Vector h1 = h.segment(first_link_, links_), h2 = h.segment(first_motor_, links_);
  Eigen::LLT<Matrix> motor(Hmm);
  if (motor.info() != Eigen::Success) return std::nullopt;
  const Matrix X = motor.solve(Hqm.transpose()).transpose();  // H_qm H_mm^-1 (H_mm symmetric)
  const Matrix S = Hqq - X * Hqm.transpose();                 // (44c)
  Eigen::LLT<Matrix> schur(S);
  if (schur.info() != Eigen::Success) return std::nullopt;
  Decoupling d;
  d.A = -schur.solve(X);                   // (44a)
  d.G = -d.A * h2 - schur.solve(h1);       // (44b)
  const double norm = d.A.norm();
  d.measure = norm > 0 ? std::abs(d.A.determinant()) / std::pow(norm, links_) : 0.0;
  return d;
}

ControlResult FeedbackLinearizationController::compute_with_state(double t, const Vector& q, const Vector& qd,
                                                                  const Vector& z, Vector& tau) const {
  tau = Vector::Zero(model_.dof());
  LinkReferenceSample ref;
  ControlResult status = reference_->sample(t, z.tail(reference_->state_size()), ref);
  if (!status.ok) return status;
  std::optional<Decoupling> d = decoupling(q, qd);
  if (!d) return ControlResult::singular("H_mm or S (eq. 44c) is not positive definite");
  if (!(d->measure > gains_.singular_threshold))
    return ControlResult::singular(fmt::format(
        "the decoupling matrix A (paper 2 eq. 44a) is singular: |det A| / ||A||^N = {:.3g} <= {:.3g} "
        "(configuration on the set of eq. 47)", d->measure, gains_.singular_threshold));
  const Vector e = ref.q - q.segment(first_link_, links_), e_dot = ref.qd - qd.segment(first_link_, links_);
  const Vector v = ref.qdd + gains_.kp.cwiseProduct(e) + gains_.kd.cwiseProduct(e_dot) +
                   gains_.ki.cwiseProduct(z.head(links_));
  const Vector u = d->A.partialPivLu().solve(v - d->G);  // (45)
  // Q = N tau with tau = N_m^-1 u: only the motor rows are driven (eq. 19c).
  const Vector motor_torque = motor_rows_inverse_ * u;
  tau = model_.motor_input() * motor_torque;
  return ControlResult::success();
}

void FeedbackLinearizationController::state_derivative(double t, const Vector& q, const Vector&, const Vector& z,
                                                       Vector& dz) const {
  dz = Vector::Zero(state_size());
  LinkReferenceSample ref;
  const Vector zr = z.tail(reference_->state_size());
  if (!reference_->sample(t, zr, ref).ok) return;
  dz.head(links_) = ref.q - q.segment(first_link_, links_);
  Vector dzr;
  reference_->state_derivative(t, zr, dzr);
  dz.tail(reference_->state_size()) = dzr;
}

std::vector<std::string> FeedbackLinearizationController::output_columns() const {
  std::vector<std::string> c;
  for (int k = 0; k < links_; ++k) c.push_back(model_.coordinate_names()[first_link_ + k] + "_des");
  if (reference_->cartesian()) {
    c.emplace_back("ee_x_des");
    c.emplace_back("ee_y_des");
  }
  c.emplace_back("decoupling_measure");
  return c;
}

std::vector<double> FeedbackLinearizationController::outputs(double t, const Vector& q, const Vector& qd,
                                                             const Vector& z) const {
  LinkReferenceSample ref;
  std::vector<double> out;
  const bool ok = reference_->sample(t, z.tail(reference_->state_size()), ref).ok;
  for (int k = 0; k < links_; ++k) out.push_back(ok ? ref.q[k] : NAN);
  if (reference_->cartesian()) {
    const Eigen::Vector2d x = ok && ref.ee_desired ? *ref.ee_desired : Eigen::Vector2d(NAN, NAN);
    out.push_back(x[0]);
    out.push_back(x[1]);
  }
  std::optional<Decoupling> d = decoupling(q, qd);
  out.push_back(d ? d->measure : NAN);
  return out;
}

}  // namespace recoverdyn::runtime
