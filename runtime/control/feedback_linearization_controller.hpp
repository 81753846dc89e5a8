// Paper 2's static feedback linearization with integral action, eq. (45), for a flexible-joint
// robot with coordinates [q, theta_m] (free-floating: base eliminated, eq. 23; or fixed base).
// Rows of H Theta_dd + C Theta_d + spring + damping = N tau (the generated kernels):
//     H_qq q_dd + H_qm theta_m_dd + h1 = 0          (25a), h1 = link rows of (C Theta_d + spring + damping)
//     H_qm^T q_dd + H_mm theta_m_dd + h2 = u        (25b), h2 = motor rows, u = n tau (42b)
// Eliminating theta_m_dd (42a): q_dd = A u + G (43) with
//     S = H_qq - H_qm H_mm^-1 H_qm^T (44c),  A = -S^-1 H_qm H_mm^-1 (44a),  G = -A h2 - S^-1 h1 (44b),
// and u = A^-1 (-G + q_dd,d + Kp e + Kd e_dot + KI int e) (45), e = q_d - q, gives
//     e_ddd + Kd e_dd + Kp e_d + KI e = 0   (46a, differentiated once; stable iff kd kp > ki, 46b).
// With the model's spring sign (link rows -K (theta_m - q)), h1 = C1 - K (theta_m - q) - B (...)
// is eq. (26a) as printed, and h2 = C2 + K (...) + B (...) is (26b).
// Computed numerically from H, bias and the spring / damper kernels at each call. On the set
// det A = 0 (paper 2 eq. 47: 0D2* = a20 cos(q1 + q2) + a21 cos q2 + a22 = 0 for the planar
// example) the law does not exist: the controller returns a singular status when the scale-free
// measure |det A| / ||A||_F^N drops below singular_threshold instead of dividing by det A ~ 0.
#pragma once

#include "runtime/control/stateful_controller.hpp"
#include "runtime/trajectory/link_reference.hpp"

#include <memory>

namespace recoverdyn::runtime {

struct FeedbackLinearizationGains {
  Vector kp, kd, ki;  // per link coordinate (1/s^2, 1/s, 1/s^3)
  double singular_threshold = 1e-6;
};

class FeedbackLinearizationController : public StatefulController {
 public:
  FeedbackLinearizationController(const RobotModel& model, FeedbackLinearizationGains gains,
                                  std::shared_ptr<const LinkReference> reference);
  std::string description() const override;
  int state_size() const override;  // int e (N) + the reference's states
  Vector initial_state(const Vector& q0, const Vector& qd0) const override;
  ControlResult compute_with_state(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& tau) const override;
  void state_derivative(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& dz) const override;
  std::vector<std::string> output_columns() const override;
  std::vector<double> outputs(double t, const Vector& q, const Vector& qd, const Vector& z) const override;

  struct Decoupling {
    Matrix A;       // decoupling matrix (44a)
    Vector G;       // drift (44b)
    double measure = 0;  // |det A| / ||A||_F^N
  };
  // A(q) and G(Theta, Theta_dot) at a state; nullopt when H_mm or S cannot be factored.
  std::optional<Decoupling> decoupling(const Vector& q, const Vector& qd) const;

 private:
  const RobotModel& model_;
  FeedbackLinearizationGains gains_;
  std::shared_ptr<const LinkReference> reference_;
  int links_, first_link_, first_motor_;
  Matrix motor_rows_inverse_;  // (N_m)^-1: motor torque from u
};

}  // namespace recoverdyn::runtime
