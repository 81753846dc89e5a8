// np2015_flexible_planar: Eigen::Matrix overloads of the generated kernels (row-major matrices).
// Generated from robots/np2015_flexible_planar.yaml; do not edit.
#pragma once

#include <Eigen/Core>

#include "np2015_flexible_planar.hpp"

namespace recoverdyn::generated::np2015_flexible_planar {

inline double potential_energy(const Eigen::Matrix<double, 4, 1>& q, const Parameters& p = Parameters{}) {
  return potential_energy(q.data(), p);
}
inline void spring_force(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 4, 1>& f, const Parameters& p = Parameters{}) {
  return spring_force(q.data(), f.data(), p);
}
inline void damping_force(const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 1>& f, const Parameters& p = Parameters{}) {
  return damping_force(qd.data(), f.data(), p);
}
inline void motor_input(Eigen::Matrix<double, 4, 2, Eigen::RowMajor>& N, const Parameters& p = Parameters{}) {
  return motor_input(N.data(), p);
}
inline void full_mass_matrix(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 7, 7, Eigen::RowMajor>& Hf, const Parameters& p = Parameters{}) {
  return full_mass_matrix(q.data(), Hf.data(), p);
}
inline void mass_matrix(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& H, const Parameters& p = Parameters{}) {
  return mass_matrix(q.data(), H.data(), p);
}
inline void bias(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 1>& b, const Parameters& p = Parameters{}) {
  return bias(q.data(), qd.data(), b.data(), p);
}
inline void coriolis_matrix(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& C, const Parameters& p = Parameters{}) {
  return coriolis_matrix(q.data(), qd.data(), C.data(), p);
}
inline void christoffel(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 16, 4, Eigen::RowMajor>& gamma, const Parameters& p = Parameters{}) {
  return christoffel(q.data(), gamma.data(), p);
}
inline double kinetic_energy(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, const Parameters& p = Parameters{}) {
  return kinetic_energy(q.data(), qd.data(), p);
}
inline void momentum(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 1>& momentum_vector, const Parameters& p = Parameters{}) {
  return momentum(q.data(), qd.data(), momentum_vector.data(), p);
}
inline void base_velocity(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 1, 1>& omega0, Eigen::Matrix<double, 2, 1>& v0, const Parameters& p = Parameters{}) {
  return base_velocity(q.data(), qd.data(), omega0.data(), v0.data(), p);
}
inline void generalized_jacobian(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 3, 4, Eigen::RowMajor>& J, const Parameters& p = Parameters{}) {
  return generalized_jacobian(q.data(), J.data(), p);
}
inline void base_cm_from_system_cm(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 3, 1>& r, const Parameters& p = Parameters{}) {
  return base_cm_from_system_cm(q.data(), r.data(), p);
}
inline void dynamics(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& H, Eigen::Matrix<double, 4, 1>& h, const Parameters& p = Parameters{}) {
  return dynamics(q.data(), qd.data(), H.data(), h.data(), p);
}
inline void nonlinear_effects(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, Eigen::Matrix<double, 4, 1>& h, const Parameters& p = Parameters{}) {
  return nonlinear_effects(q.data(), qd.data(), h.data(), p);
}
inline void inverse_dynamics(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, const Eigen::Matrix<double, 4, 1>& qdd, Eigen::Matrix<double, 4, 1>& tau, const Parameters& p = Parameters{}) {
  return inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), p);
}
inline Status forward_dynamics(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, const Eigen::Matrix<double, 4, 1>& tau, Eigen::Matrix<double, 4, 1>& qdd, const Parameters& p = Parameters{}) {
  return forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data(), p);
}
inline void inverse_dynamics_derivatives(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, const Eigen::Matrix<double, 4, 1>& qdd, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& dtau_dq, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& dtau_dqd, const Parameters& p = Parameters{}) {
  return inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), dtau_dq.data(), dtau_dqd.data(), p);
}
inline Status forward_dynamics_derivatives(const Eigen::Matrix<double, 4, 1>& q, const Eigen::Matrix<double, 4, 1>& qd, const Eigen::Matrix<double, 4, 1>& tau, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& dqdd_dq, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& dqdd_dqd, Eigen::Matrix<double, 4, 4, Eigen::RowMajor>& dqdd_dtau, const Parameters& p = Parameters{}) {
  return forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), dqdd_dq.data(), dqdd_dqd.data(), dqdd_dtau.data(), p);
}
inline void end_effector(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 3, 1>& x, const Parameters& p = Parameters{}) {
  return end_effector(q.data(), x.data(), p);
}
inline void end_effector_jacobian(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 3, 4, Eigen::RowMajor>& J, const Parameters& p = Parameters{}) {
  return end_effector_jacobian(q.data(), J.data(), p);
}
inline void link_origins(const Eigen::Matrix<double, 4, 1>& q, Eigen::Matrix<double, 2, 3, Eigen::RowMajor>& origins, const Parameters& p = Parameters{}) {
  return link_origins(q.data(), origins.data(), p);
}

}  // namespace recoverdyn::generated::np2015_flexible_planar
