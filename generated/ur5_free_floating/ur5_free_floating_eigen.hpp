// ur5_free_floating: Eigen::Matrix overloads of the generated kernels (row-major matrices).
// Generated from robots/ur5_free_floating.yaml; do not edit.
#pragma once

#include <Eigen/Core>

#include "ur5_free_floating.hpp"

namespace recoverdyn::generated::ur5_free_floating {

inline void full_mass_matrix(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 12, 12, Eigen::RowMajor>& Hf, const Parameters& p = Parameters{}) {
  return full_mass_matrix(q.data(), Hf.data(), p);
}
inline void mass_matrix(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H, const Parameters& p = Parameters{}) {
  return mass_matrix(q.data(), H.data(), p);
}
inline void bias(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 6, 1>& b, const Parameters& p = Parameters{}) {
  return bias(q.data(), qd.data(), b.data(), p);
}
inline void coriolis_matrix(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& C, const Parameters& p = Parameters{}) {
  return coriolis_matrix(q.data(), qd.data(), C.data(), p);
}
inline double kinetic_energy(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, const Parameters& p = Parameters{}) {
  return kinetic_energy(q.data(), qd.data(), p);
}
inline void momentum(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 6, 1>& momentum_vector, const Parameters& p = Parameters{}) {
  return momentum(q.data(), qd.data(), momentum_vector.data(), p);
}
inline void base_velocity(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 3, 1>& omega0, Eigen::Matrix<double, 3, 1>& v0, const Parameters& p = Parameters{}) {
  return base_velocity(q.data(), qd.data(), omega0.data(), v0.data(), p);
}
inline void generalized_jacobian(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 3, 6, Eigen::RowMajor>& J, const Parameters& p = Parameters{}) {
  return generalized_jacobian(q.data(), J.data(), p);
}
inline void base_cm_from_system_cm(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 3, 1>& r, const Parameters& p = Parameters{}) {
  return base_cm_from_system_cm(q.data(), r.data(), p);
}
inline void dynamics(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& H, Eigen::Matrix<double, 6, 1>& h, const Parameters& p = Parameters{}) {
  return dynamics(q.data(), qd.data(), H.data(), h.data(), p);
}
inline void nonlinear_effects(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, Eigen::Matrix<double, 6, 1>& h, const Parameters& p = Parameters{}) {
  return nonlinear_effects(q.data(), qd.data(), h.data(), p);
}
inline void inverse_dynamics(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, const Eigen::Matrix<double, 6, 1>& qdd, Eigen::Matrix<double, 6, 1>& tau, const Parameters& p = Parameters{}) {
  return inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), p);
}
inline Status forward_dynamics(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, const Eigen::Matrix<double, 6, 1>& tau, Eigen::Matrix<double, 6, 1>& qdd, const Parameters& p = Parameters{}) {
  return forward_dynamics(q.data(), qd.data(), tau.data(), qdd.data(), p);
}
inline void inverse_dynamics_derivatives(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, const Eigen::Matrix<double, 6, 1>& qdd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& dtau_dq, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& dtau_dqd, const Parameters& p = Parameters{}) {
  return inverse_dynamics_derivatives(q.data(), qd.data(), qdd.data(), dtau_dq.data(), dtau_dqd.data(), p);
}
inline Status forward_dynamics_derivatives(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& qd, const Eigen::Matrix<double, 6, 1>& tau, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& dqdd_dq, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& dqdd_dqd, Eigen::Matrix<double, 6, 6, Eigen::RowMajor>& dqdd_dtau, const Parameters& p = Parameters{}) {
  return forward_dynamics_derivatives(q.data(), qd.data(), tau.data(), dqdd_dq.data(), dqdd_dqd.data(), dqdd_dtau.data(), p);
}
inline void end_effector(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 3, 1>& x, const Parameters& p = Parameters{}) {
  return end_effector(q.data(), x.data(), p);
}
inline void end_effector_jacobian(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 3, 6, Eigen::RowMajor>& J, const Parameters& p = Parameters{}) {
  return end_effector_jacobian(q.data(), J.data(), p);
}
inline void link_origins(const Eigen::Matrix<double, 6, 1>& q, Eigen::Matrix<double, 6, 3, Eigen::RowMajor>& origins, const Parameters& p = Parameters{}) {
  return link_origins(q.data(), origins.data(), p);
}

}  // namespace recoverdyn::generated::ur5_free_floating
