// O(n) symbolic recursions over the kinematic tree (serial chains included; parent array
// lambda(k) = KinematicModel::parents), for kernels that are called in loops, in
// LINK-LOCAL frames (Featherstone's spatial algebra; Khalil's customized Newton-Euler): every
// body's quantities are expressed in its own frame, where its inertia is a constant and the
// parent-to-child transform depends on its own joint only (a constant placement times the joint
// rotation, with exact zeros and ones that GiNaC folds away). The link-local data are read off
// the base-frame kinematic model exactly: R_(k-1)^T R_k depends on q_k only, so it is evaluated
// at q_1 = ... = q_(k-1) = 0 (c = 1, s = 0), an exact torus point. Results are reported in the
// conventions of the base frame (angular part first, reference point at the base-frame origin)
// for the base rows; joint rows s_k . f_k are frame-invariant. Built as a sequence of bindings
// so that CSE keeps the recursion structure instead of GiNaC re-flattening every partial sum.
//   composite rigid body algorithm   H_ij = s_i^T I^c_max(i,j) s_j, I^c_j = inertia of bodies j..N
//                                    (free-floating: base columns S_b, H_bb = S_b^T I^c_0 S_b)
//   recursive Newton-Euler           tau = RNEA(q, qd, qdd): v_k = v_(k-1) + s_k qd_k,
//                                    a_k = a_(k-1) + v_k x s_k qd_k + s_k qdd_k,
//                                    f_k = I_k a_k + v_k x* I_k v_k, tau_k = s_k . sum_(j>=k) f_j
// With zero accelerations (and, for a free-floating base, the base twist as the velocity of
// body 0 at zero base acceleration) the RNEA gives the velocity-product terms C qd: in the base
// frame the base rows are the quasi-velocity (Euler-Poincare) equations, since the spatial
// acceleration of a body in its own coordinates is the derivative of its body twist.
// Spatial inertia of body k about the origin: (m, h = m c, A = I_c + m (|c|^2 1 - c c^T)).
// Sources: link-local data and the CRBA in spatial_recursions.cpp, the Newton-Euler passes in
// newton_euler.cpp, the free-floating elimination in base_elimination.cpp.
#pragma once

#include "generator/dynamics/binding_derivatives.hpp"
#include "generator/model/kinematic_model.hpp"

#include <ginac/ginac.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace recoverdyn {

// Can the recursions describe this model? (Serial chain of rigid links; not with flexible-joint
// rotors, whose kinetic energy the Lagrangian path handles.)
bool spatial_recursions_apply(const KinematicModel& model);

class SpatialRecursions {
 public:
  // base_twist: free-floating base twist symbols in H's order (planar vx, vy, w; spatial v(3),
  // w(3)); empty for a fixed base.
  SpatialRecursions(const KinematicModel& model, std::vector<GiNaC::ex> base_twist = {});

  // H (fixed base) or the full floating-base H (base twist first).
  GiNaC::matrix inertia();
  // RNEA generalized forces (base rows first for a floating base) for joint rates `qd` and
  // accelerations `qdd` (zeros: the bias C qd); the base acceleration is zero.
  // base_acceleration: linear acceleration of the base-frame origin (base coordinates); -g gives
  // the gravity forces with the accelerations (Featherstone's trick: a fictitious upward
  // acceleration of the base instead of a force on every body). external_wrenches: per link,
  // the wrench the environment exerts on it (link frame: fx, fy, fz, mx, my, mz), or empty.
  std::vector<GiNaC::ex> newton_euler(const std::vector<GiNaC::ex>& qd, const std::vector<GiNaC::ex>& qdd,
                                      const std::vector<GiNaC::ex>& base_acceleration = {},
                                      const std::vector<std::vector<GiNaC::ex>>& external_wrenches = {});
  // Kinetic energy 1/2 sum_k v_k . I_k v_k for the same rates (call after newton_euler, with the
  // spatial form).
  GiNaC::ex kinetic_energy() const { return kinetic_energy_; }
  // newton_euler uses Khalil's customized form (classical accelerations; angular velocity,
  // angular and linear acceleration propagated, no linear velocity) where it applies: revolute
  // joints whose axes pass through their link-frame origins (a floating base enters as its
  // angular velocity and the classical acceleration w_0 x v_0 of its origin). This forces the spatial
  // form (which also yields the kinetic energy).
  void use_spatial_form() { spatial_only_ = true; }

  // Free-floating base at zero momentum (paper 1 eqs. A2-A4), in closed form through the system
  // CM instead of a numeric 6x6 elimination. The base block of the full inertia is the CRBA's
  // root composite, H_bb = [M 1, -M [c]x; M [c]x, A] (c = h / M the system CM), and the columns
  // of H_bq are the joints' composite forces F_j = I^c_j s_j carried to the base, (f_j, n_j).
  // With the moment about the system CM n~_j = n_j - c x f_j and I_cm = A - M (|c|^2 1 - c c^T)
  // = L D L^T (symbolic, unit lower L):
  //   H*_ij = H_qq,ij - f_i . f_j / M - y_i . D^-1 y_j,   y_j = L^-1 n~_j,
  //   H_bb^-1 (f, n) = (f / M + c x x_w, x_w),  x_w = I_cm^-1 (n - c x f).
  // Forces (joint rates qd, accelerations qdd): the base twist nu_b = -H_bb^-1 H_bq qd (zero
  // momentum), one Newton-Euler pass at nu_b with zero base acceleration (base rows: the base
  // wrench w_0 = H_bq qdd + c_b, joint rows H_qq qdd + c_q), the base acceleration
  // a_b = -H_bb^-1 w_0 that makes the base wrench vanish, and tau = (H_qq qdd + c_q) + H_bq^T a_b
  // = H* qdd + C* qd. `definiteness`: (M, A_xx, A_yy, A_zz, D_0, D_1, D_2) for a spatial base,
  // (M, A_zz, I_cm,zz) for a planar one; H_bb is positive definite iff M > 0 and every D_k > 0
  // (the kernels compare them to the largest diagonal entry before trusting the result).
  // Requires the constructor's base twist (placeholders; it is replaced by nu_b).
  struct ReducedDynamics {
    GiNaC::matrix inertia;            // H* (empty unless asked)
    std::vector<GiNaC::ex> forces;    // H* qdd + C* qd (empty unless asked)
    std::vector<GiNaC::ex> definiteness;
  };
  ReducedDynamics reduced_dynamics(bool with_inertia, const std::vector<GiNaC::ex>& qd = {},
                                   const std::vector<GiNaC::ex>& qdd = {});

  const Bindings& bindings() const { return bindings_; }
  // The base twist: the constructor's symbols, or after reduced_dynamics with rates the
  // zero-momentum twist nu_b (in terms of the bindings), in the same order.
  const std::vector<GiNaC::ex>& base_twist() const { return base_twist_; }

 private:
  using V3 = std::array<GiNaC::ex, 3>;
  struct Motion {
    V3 w, v;
  };
  struct BodyInertia {
    GiNaC::ex m;
    V3 h;
    std::array<GiNaC::ex, 6> A;  // xx, yy, zz, xy, xz, yz
  };
  GiNaC::ex bind(const GiNaC::ex& e, const std::string& stem);
  V3 bind(const V3& v, const std::string& stem);
  Motion bind(const Motion& m, const std::string& stem);
  Motion apply(const BodyInertia& I, const Motion& s) const;  // momentum (angular, linear)
  // into += m over a tree's children: the first child's vector is taken as it is (no binding),
  // so a serial chain's recursion is the same sequence of bindings as before the parent array.
  void accumulate(Motion& into, const Motion& m, const std::string& stem);
  std::vector<Motion> base_columns() const;
  // Link k's placement in its parent's frame (parent of link 1: the base-frame coordinates):
  // x_parent = rotation x_child + offset.
  struct LocalTransform {
    std::array<GiNaC::ex, 9> rotation;  // row-major, child axes -> parent axes
    V3 offset;                          // child origin, parent coordinates
  };
  Motion to_child(const LocalTransform& X, const Motion& m);       // motion vector, parent -> child
  Motion to_parent(const LocalTransform& X, const Motion& f);      // force vector, child -> parent
  BodyInertia to_parent(const LocalTransform& X, const BodyInertia& I);

  const KinematicModel& model_;
  std::vector<GiNaC::ex> base_twist_;
  Bindings bindings_;
  int counter_ = 0;
  std::vector<Motion> axes_;          // s_k, joint k (0-based), in link k's frame
  std::vector<BodyInertia> bodies_;   // [0] base (base-frame coordinates), [k] link k (its own frame)
  std::vector<LocalTransform> placements_;  // [k]: link k+1 in its parent's frame
  GiNaC::ex kinetic_energy_ = 0;
  bool spatial_only_ = false;
  bool classical_applies() const;
  std::vector<GiNaC::ex> newton_euler_classical(const std::vector<GiNaC::ex>& qd, const std::vector<GiNaC::ex>& qdd,
                                                const std::vector<GiNaC::ex>& base_acceleration,
                                                const std::vector<std::vector<GiNaC::ex>>& external_wrenches);
};

}  // namespace recoverdyn
