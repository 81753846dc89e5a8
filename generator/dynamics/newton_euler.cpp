// Recursive Newton-Euler in link frames: the spatial form (any joint; also the kinetic energy)
// and Khalil's customized form (revolute joints through their link origins).
#include "generator/dynamics/spatial_algebra.hpp"
#include "generator/dynamics/spatial_recursions.hpp"

namespace recoverdyn {

using namespace GiNaC;
using namespace spatial;

std::vector<ex> SpatialRecursions::newton_euler(const std::vector<ex>& qd, const std::vector<ex>& qdd,
                                                const std::vector<ex>& base_acceleration,
                                                const std::vector<std::vector<ex>>& external_wrenches) {
  if (!spatial_only_ && classical_applies()) return newton_euler_classical(qd, qdd, base_acceleration, external_wrenches);
  const std::size_t n = axes_.size();
  std::vector<Motion> base = base_columns();
  // Base twist in base-frame coordinates; zero base acceleration.
  Motion v{{0, 0, 0}, {0, 0, 0}}, a{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t r = 0; r < base.size(); ++r) {
    v.w = add(v.w, scale(base[r].w, base_twist_[r]));
    v.v = add(v.v, scale(base[r].v, base_twist_[r]));
  }
  v = bind(v, "v");
  if (!base_acceleration.empty()) a.v = {base_acceleration[0], base_acceleration[1], base_acceleration[2]};
  kinetic_energy_ = 0;
  auto body_force = [&](const BodyInertia& I, const Motion& vel, const Motion& acc) {
    Motion P = bind(apply(I, vel), "P");
    kinetic_energy_ += (dot(vel.w, P.w) + dot(vel.v, P.v)) / 2;
    Motion Ia = apply(I, acc);
    // f = I a + v x* (I v), v x* (n, f) = (w x n + v x f, w x f)
    return Motion{add(Ia.w, add(cross(vel.w, P.w), cross(vel.v, P.v))), add(Ia.v, cross(vel.w, P.v))};
  };
  Motion f0 = body_force(bodies_[0], v, a);
  const std::vector<int>& parent = model_.parents;
  std::vector<Motion> link_v(n + 1), link_a(n + 1);  // [k + 1]: link k, [0]: the base
  link_v[0] = v;
  link_a[0] = a;
  std::vector<Motion> f(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Motion& s = axes_[k];
    Motion vs{scale(s.w, qd[k]), scale(s.v, qd[k])};
    v = link_v[static_cast<std::size_t>(parent[k] + 1)];
    a = link_a[static_cast<std::size_t>(parent[k] + 1)];
    // Link k's frame (p its parent): v_k = X_k v_p + s_k qd_k, a_k = X_k a_p + v_k x (s_k qd_k) + s_k qdd_k,
    // (w, u) x (w', u') = (w x w', w x u' + u x w').
    Motion v_parent = bind(to_child(placements_[k], v), "vp");
    Motion v_next = bind(Motion{add(v_parent.w, vs.w), add(v_parent.v, vs.v)}, "v");
    Motion a_parent = bind(to_child(placements_[k], a), "ap");
    Motion a_next{add(a_parent.w, add(cross(v_next.w, vs.w), scale(s.w, qdd[k]))),
                  add(a_parent.v, add(add(cross(v_next.w, vs.v), cross(v_next.v, vs.w)), scale(s.v, qdd[k])))};
    a = bind(a_next, "a");
    v = v_next;
    link_v[k + 1] = v;
    link_a[k + 1] = a;
    Motion fk = body_force(bodies_[k + 1], v, a);
    if (k < external_wrenches.size() && !external_wrenches[k].empty()) {
      const std::vector<ex>& w = external_wrenches[k];  // (fx, fy, fz, mx, my, mz), link frame
      fk = Motion{sub(fk.w, V3{w[3], w[4], w[5]}), sub(fk.v, V3{w[0], w[1], w[2]})};
    }
    f[k] = bind(fk, "f");
  }
  std::vector<ex> tau(base.size() + n);
  // children[k + 1]: the forces of link k's subtrees carried to its frame ([0]: the base's).
  std::vector<Motion> children(n + 1, Motion{{0, 0, 0}, {0, 0, 0}});
  Motion F;
  for (std::size_t k = n; k-- > 0;) {
    const Motion& sub_trees = children[k + 1];
    F = bind(Motion{add(sub_trees.w, f[k].w), add(sub_trees.v, f[k].v)}, "Fsum");
    tau[base.size() + k] = dot(axes_[k].w, F.w) + dot(axes_[k].v, F.v);
    if (parent[k] >= 0 || !base.empty()) accumulate(children[static_cast<std::size_t>(parent[k] + 1)], bind(to_parent(placements_[k], F), "Fsum"), "Fsum");
  }
  if (!base.empty()) {
    F = Motion{add(children[0].w, f0.w), add(children[0].v, f0.v)};
    for (std::size_t r = 0; r < base.size(); ++r) tau[r] = dot(base[r].w, F.w) + dot(base[r].v, F.v);
  }
  return tau;
}

bool SpatialRecursions::classical_applies() const {
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    if (model_.joints[k].kind != CoordinateKind::revolute) return false;
    for (const ex& e : axes_[k].v)
      if (!e.is_zero()) return false;
  }
  return true;
}

// Khalil & Kleinfinger's customized Newton-Euler in link frames (Khalil & Dombre, ch. 9), with
// the link-origin inertial parameters MS = m c (here h) and J (here A, about the origin):
//   w_k  = E^T w_(k-1) + z_k qd_k
//   dw_k = E^T dw_(k-1) + z_k qdd_k + (E^T w_(k-1)) x z_k qd_k
//   dV_k = E^T (dV_(k-1) + dw_(k-1) x r_k + w_(k-1) x (w_(k-1) x r_k)),   dV_0 = -g
//   F_k  = m dV_k + dw_k x MS + w_k x (w_k x MS),   M_k = J dw_k + w_k x (J w_k) + MS x dV_k
//   f_k  = F_k + E_(k+1) f_(k+1),   n_k = M_k + E_(k+1) n_(k+1) + r_(k+1) x E_(k+1) f_(k+1),
//   tau_k = z_k . n_k.
// No linear velocity is propagated; zeros of E, r and z fold away symbolically.
std::vector<ex> SpatialRecursions::newton_euler_classical(const std::vector<ex>& qd, const std::vector<ex>& qdd,
                                                          const std::vector<ex>& base_acceleration,
                                                          const std::vector<std::vector<ex>>& external_wrenches) {
  const std::size_t n = axes_.size();
  auto transpose_times = [](const std::array<ex, 9>& E, const V3& a) {
    return V3{E[0] * a[0] + E[3] * a[1] + E[6] * a[2], E[1] * a[0] + E[4] * a[1] + E[7] * a[2],
              E[2] * a[0] + E[5] * a[1] + E[8] * a[2]};
  };
  auto inertia_times = [](const std::array<ex, 6>& A, const V3& w) {
    return V3{A[0] * w[0] + A[3] * w[1] + A[4] * w[2], A[3] * w[0] + A[1] * w[1] + A[5] * w[2],
              A[4] * w[0] + A[5] * w[1] + A[2] * w[2]};
  };
  V3 w{0, 0, 0}, dw{0, 0, 0}, dV{0, 0, 0};
  if (!base_acceleration.empty()) dV = {base_acceleration[0], base_acceleration[1], base_acceleration[2]};
  // U = [dw]x + [w]x [w]x (Khalil's U_j): U x = dw x x + w x (w x x), shared by the link's own
  // first-moment term U MS and the next link's origin acceleration U r.
  std::array<ex, 9> U = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  auto U_times = [&](const V3& x) {
    return V3{U[0] * x[0] + U[1] * x[1] + U[2] * x[2], U[3] * x[0] + U[4] * x[1] + U[5] * x[2],
              U[6] * x[0] + U[7] * x[1] + U[8] * x[2]};
  };
  auto set_U = [&] {
    const ex wxx = bind(w[0] * w[0], "ww"), wyy = bind(w[1] * w[1], "ww"), wzz = bind(w[2] * w[2], "ww");
    const ex wxy = bind(w[0] * w[1], "ww"), wxz = bind(w[0] * w[2], "ww"), wyz = bind(w[1] * w[2], "ww");
    U = {-(wyy + wzz), wxy - dw[2], wxz + dw[1], wxy + dw[2], -(wxx + wzz), wyz - dw[0],
         wxz - dw[1], wyz + dw[0], -(wxx + wyy)};
    for (ex& e : U) e = bind(e, "U");
  };
  // Force and moment about the origin of one body (link-origin parameters h = MS, A = J).
  auto body_force = [&](const BodyInertia& I) {
    V3 F = add(scale(dV, I.m), U_times(I.h));
    V3 M = add(inertia_times(I.A, dw), add(cross(w, bind(inertia_times(I.A, w), "Jw")), cross(I.h, dV)));
    return Motion{M, F};
  };
  // Floating base with twist (v_0, w_0) (base frame, at its origin) and zero quasi-velocity
  // derivative: dw_0 = 0 and the classical acceleration of the origin dV_0 = w_0 x v_0 (the
  // derivative of v_0 in the rotating base frame is zero). The base rows are then the base's
  // Newton-Euler balance, which are the Euler-Poincare rows of the quasi-velocity equations.
  const std::vector<Motion> base = base_columns();
  Motion base_force{{0, 0, 0}, {0, 0, 0}};
  if (!base.empty()) {
    V3 v0{0, 0, 0};
    for (std::size_t r = 0; r < base.size(); ++r) {
      w = add(w, scale(base[r].w, base_twist_[r]));
      v0 = add(v0, scale(base[r].v, base_twist_[r]));
    }
    w = bind(w, "w");
    dV = bind(add(dV, cross(w, bind(v0, "v"))), "dV");
    set_U();
    base_force = body_force(bodies_[0]);
  }
  auto is_zero = [](const V3& v) { return v[0].is_zero() && v[1].is_zero() && v[2].is_zero(); };
  // f[k]: moment about the origin and the force WITHOUT its m_k dV_k part, which the backward
  // pass adds as (sum of the masses carried) dV_k: across a joint whose link origin coincides
  // with its parent's (r_k = 0, as at a spherical wrist), dV_k = E^T dV_(k-1), so
  // E (m dV_k) = m dV_(k-1) and the masses are summed instead of rotating their forces back.
  std::vector<Motion> f(n);
  std::vector<V3> link_dV(n);
  const std::vector<int>& parent = model_.parents;
  // The parents' state ([k + 1]: link k, [0]: the base) and which links carry others.
  std::vector<V3> state_w(n + 1), state_dw(n + 1), state_dV(n + 1);
  std::vector<std::array<ex, 9>> state_U(n + 1);
  state_w[0] = w, state_dw[0] = dw, state_dV[0] = dV, state_U[0] = U;
  std::vector<bool> has_children(n, false);
  for (std::size_t k = 0; k < n; ++k)
    if (parent[k] >= 0) has_children[static_cast<std::size_t>(parent[k])] = true;
  for (std::size_t k = 0; k < n; ++k) {
    const LocalTransform& X = placements_[k];
    const V3& z = axes_[k].w;
    const std::size_t p = static_cast<std::size_t>(parent[k] + 1);
    w = state_w[p], dw = state_dw[p], dV = state_dV[p], U = state_U[p];
    dV = bind(transpose_times(X.rotation, add(dV, U_times(X.offset))), "dV");
    link_dV[k] = dV;
    V3 w_parent = bind(transpose_times(X.rotation, w), "wp");
    w = bind(add(w_parent, scale(z, qd[k])), "w");
    dw = bind(add(transpose_times(X.rotation, dw), add(scale(z, qdd[k]), scale(cross(w_parent, z), qd[k]))), "dw");
    set_U();
    state_w[k + 1] = w, state_dw[k + 1] = dw, state_dV[k + 1] = dV, state_U[k + 1] = U;
    const BodyInertia& I = bodies_[k + 1];
    Motion fk = body_force(I);
    fk.v = U_times(I.h);
    // A leaf's U serves only U MS; with a general MS, dw x MS + w x (w x MS) needs three
    // additions fewer (and three multiplications more) than forming U.
    if (!has_children[k] && !I.h[0].is_zero() && !I.h[1].is_zero() && !I.h[2].is_zero())
      fk.v = add(cross(dw, I.h), cross(w, bind(cross(w, I.h), "wh")));
    if (k < external_wrenches.size() && !external_wrenches[k].empty()) {
      const std::vector<ex>& e = external_wrenches[k];  // (fx, fy, fz, mx, my, mz), link frame
      fk = Motion{sub(fk.w, V3{e[3], e[4], e[5]}), sub(fk.v, V3{e[0], e[1], e[2]})};
    }
    f[k] = fk;
  }
  std::vector<ex> tau(base.size() + n);
  // children[k + 1]: link k's subtrees' forces in its frame, carried[k + 1] the masses whose
  // m dV they still lack ([0]: the base's).
  std::vector<Motion> children(n + 1, Motion{{0, 0, 0}, {0, 0, 0}});
  std::vector<ex> carried(n + 1, ex(0));
  for (std::size_t k = n; k-- > 0;) {
    const ex carried_mass = bind(carried[k + 1] + bodies_[k + 1].m, "Mc");
    Motion total = bind(Motion{add(f[k].w, children[k + 1].w), add(f[k].v, children[k + 1].v)}, "nf");
    tau[base.size() + k] = dot(axes_[k].w, total.w);
    if (parent[k] < 0 && base.empty()) continue;
    const std::size_t p = static_cast<std::size_t>(parent[k] + 1);
    if (parent[k] >= 0 && is_zero(placements_[k].offset)) {
      const auto& E = placements_[k].rotation;
      auto times = [&](const V3& a) {
        return V3{E[0] * a[0] + E[1] * a[1] + E[2] * a[2], E[3] * a[0] + E[4] * a[1] + E[5] * a[2],
                  E[6] * a[0] + E[7] * a[1] + E[8] * a[2]};
      };
      accumulate(children[p], bind(Motion{times(total.w), times(total.v)}, "nf"), "nf");
      carried[p] = carried[p].is_zero() ? carried_mass : bind(carried[p] + carried_mass, "Mc");
      continue;
    }
    total.v = bind(add(total.v, scale(link_dV[k], carried_mass)), "nf");
    accumulate(children[p], bind(to_parent(placements_[k], total), "nf"), "nf");
  }
  if (!base.empty()) {
    Motion total = Motion{add(children[0].w, base_force.w), add(children[0].v, base_force.v)};
    for (std::size_t r = 0; r < base.size(); ++r) tau[r] = dot(base[r].w, total.w) + dot(base[r].v, total.v);
  }
  return tau;
}

}  // namespace recoverdyn
