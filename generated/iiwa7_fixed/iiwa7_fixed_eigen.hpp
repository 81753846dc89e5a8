// iiwa7_fixed: Eigen::Matrix overloads of the generated kernels (row-major matrices). Generated
// from robots/iiwa7_fixed.yaml; do not edit.
#pragma once

#include <Eigen/Core>

#include "iiwa7_fixed.hpp"

namespace recoverdyn::generated::iiwa7_fixed {

inline void gravity(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 7, 1>& g, const Parameters& p = Parameters{}) {
  return gravity(q.data(), g.data(), p);
}
inline void gravity_derivative(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dg_dq, const Parameters& p = Parameters{}) {
  return gravity_derivative(q.data(), dg_dq.data(), p);
}
inline double potential_energy(const Eigen::Matrix<double, 7, 1>& q, const Parameters& p = Parameters{}) {
  return potential_energy(q.data(), p);
}
inline void mass_matrix(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& H, const Parameters& p = Parameters{}) {
  return mass_matrix(q.data(), H.data(), p);
}
inline void bias(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 7, 1>& b, const Parameters& p = Parameters{}) {
  return bias(q.data(), qd.data(), b.data(), p);
}
inline void coriolis_matrix(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& C, const Parameters& p = Parameters{}) {
  return coriolis_matrix(q.data(), qd.data(), C.data(), p);
}
inline double kinetic_energy(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Parameters& p = Parameters{}) {
  return kinetic_energy(q.data(), qd.data(), p);
}
inline void momentum(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 7, 1>& momentum_vector, const Parameters& p = Parameters{}) {
  return momentum(q.data(), qd.data(), momentum_vector.data(), p);
}
inline void dynamics(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& H, Eigen::Matrix<double, 7, 1>& h, const Parameters& p = Parameters{}) {
  return dynamics(q.data(), qd.data(), H.data(), h.data(), p);
}
inline void nonlinear_effects(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 7, 1>& h, const Parameters& p = Parameters{}) {
  return nonlinear_effects(q.data(), qd.data(), h.data(), p);
}
inline void inverse_dynamics(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 7, 1>& qdd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}) {
  return inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), p);
}
inline Status forward_dynamics(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 7, 1>& tau, Eigen::Matrix<double, 7, 1>& qdd, const Parameters& p = Parameters{}) {
  return forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data(), p);
}
inline void inverse_dynamics_derivatives(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 7, 1>& qdd, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dtau_dq, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dtau_dqd, const Parameters& p = Parameters{}) {
  return inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), dtau_dq.data(), dtau_dqd.data(), p);
}
inline Status forward_dynamics_derivatives(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 7, 1>& tau, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dqdd_dq, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dqdd_dqd, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& dqdd_dtau, const Parameters& p = Parameters{}) {
  return forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), dqdd_dq.data(), dqdd_dqd.data(), dqdd_dtau.data(), p);
}
inline void end_effector(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 3, 1>& x, const Parameters& p = Parameters{}) {
  return end_effector(q.data(), x.data(), p);
}
inline void end_effector_jacobian(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 3, 7, Eigen::RowMajor>& J, const Parameters& p = Parameters{}) {
  return end_effector_jacobian(q.data(), J.data(), p);
}
inline void link_origins(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 7, 3, Eigen::RowMajor>& origins, const Parameters& p = Parameters{}) {
  return link_origins(q.data(), origins.data(), p);
}
inline Status reduced_dynamics_failed_q1_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q1_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q1_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q1_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q1_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q1_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q1_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q1_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q1_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q1_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q1_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q2_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q2_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q2_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q2_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q2_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q2_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q3_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q3_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q3_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q3_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q3_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q3_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q4_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q4_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q4_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q4_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q4_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q4_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q5_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q5_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q5_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q5_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q5_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q5_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q6_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q6_sacrificed_q7(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q6_sacrificed_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q6_sacrificed_q7(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q6_acting_q7(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q6_acting_q7(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q1(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q1(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q1(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q1(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q2(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q2(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q2(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q2(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q3(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q3(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q3(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q3(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q4(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q4(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q4(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q4(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q5(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q5(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q5(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q5(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}
inline Status reduced_dynamics_failed_q7_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H_reduced, Eigen::Matrix<double, 6, 1>& C_reduced, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return reduced_dynamics_failed_q7_sacrificed_q6(q.data(), qd.data(), H_reduced.data(), C_reduced.data(), p, singular_threshold);
}
inline Status failure_recovery_torque_failed_q7_sacrificed_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, const Eigen::Matrix<double, 6, 1>& z_des, const Eigen::Matrix<double, 6, 1>& kp, const Eigen::Matrix<double, 6, 1>& kd, Eigen::Matrix<double, 7, 1>& tau, const Parameters& p = Parameters{}, double singular_threshold = default_singular_threshold) {
  return failure_recovery_torque_failed_q7_sacrificed_q6(q.data(), qd.data(), z_des.data(), kp.data(), kd.data(), tau.data(), p, singular_threshold);
}
inline void pd_failure_recovery_torque_failed_q7_acting_q6(const Eigen::Matrix<double, 7, 1>& q, const Eigen::Matrix<double, 7, 1>& qd, double q_failed_des, double kp, double kd, Eigen::Matrix<double, 7, 1>& tau) {
  return pd_failure_recovery_torque_failed_q7_acting_q6(q.data(), qd.data(), q_failed_des, kp, kd, tau.data());
}

}  // namespace recoverdyn::generated::iiwa7_fixed
