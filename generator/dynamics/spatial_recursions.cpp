#include "generator/dynamics/spatial_recursions.hpp"

#include "generator/symbolic/dag_derivative.hpp"

#include <fmt/format.h>

#include <map>
#include <set>
#include <tuple>

namespace recoverdyn {

using namespace GiNaC;

namespace {
using V3 = std::array<ex, 3>;
V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
ex dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 scale(const V3& a, const ex& s) { return {a[0] * s, a[1] * s, a[2] * s}; }
V3 column(const matrix& m) { return {m(0, 0), m(1, 0), m(2, 0)}; }
}  // namespace

bool spatial_recursions_apply(const KinematicModel& model) { return model.rotors.empty() && model.motors.empty(); }

ex SpatialRecursions::bind(const ex& e, const std::string& stem) {
  if (is_a<numeric>(e) || is_a<symbol>(e)) return e;
  symbol s(fmt::format("{}_{}", stem, counter_++));
  bindings_.emplace_back(s, e);
  return s;
}
SpatialRecursions::V3 SpatialRecursions::bind(const V3& v, const std::string& stem) {
  return {bind(v[0], stem), bind(v[1], stem), bind(v[2], stem)};
}
SpatialRecursions::Motion SpatialRecursions::bind(const Motion& m, const std::string& stem) {
  return {bind(m.w, stem), bind(m.v, stem)};
}

SpatialRecursions::SpatialRecursions(const KinematicModel& model, std::vector<ex> base_twist)
    : model_(model), base_twist_(std::move(base_twist)) {
  const std::size_t n = model.joints.size();
  // Evaluation at q_i = 0 for the first `count` joints: c = 1, s = 0 (revolute), q = 0.
  auto zero_joints = [&](std::size_t count) {
    exmap m;
    for (std::size_t i = 0; i < count; ++i) {
      const Coordinate& c = model.joints[i];
      m[c.c] = 1;
      m[c.s] = 0;
      m[c.q] = 0;
    }
    return m;
  };
  auto at = [](const matrix& M, const exmap& m) {
    matrix R(M.rows(), M.cols());
    for (unsigned i = 0; i < M.rows(); ++i)
      for (unsigned j = 0; j < M.cols(); ++j) R(i, j) = M(i, j).subs(m).expand();
    return R;
  };
  auto product = [](const matrix& A, const matrix& B) {
    matrix P = A.mul(B);
    for (unsigned i = 0; i < P.rows(); ++i)
      for (unsigned j = 0; j < P.cols(); ++j) P(i, j) = P(i, j).expand();
    return P;
  };
  // Base body: base-frame coordinates, as the base twist is given.
  {
    const BodyKinematics& b = model.bodies[0];
    BodyInertia I;
    I.m = b.mass;
    V3 c = bind(column(b.com), "com");
    I.h = bind(scale(c, b.mass), "mc");
    const matrix& Ic = b.inertia;
    ex cc = dot(c, c);
    I.A = {bind(Ic(0, 0) + b.mass * (cc - c[0] * c[0]), "A"), bind(Ic(1, 1) + b.mass * (cc - c[1] * c[1]), "A"),
           bind(Ic(2, 2) + b.mass * (cc - c[2] * c[2]), "A"),  bind(Ic(0, 1) - b.mass * c[0] * c[1], "A"),
           bind(Ic(0, 2) - b.mass * c[0] * c[2], "A"),         bind(Ic(1, 2) - b.mass * c[1] * c[2], "A")};
    bodies_.push_back(I);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const BodyKinematics& b = model.bodies[k + 1];
    // Placement in the parent frame: depends on q_k only, read at q_0..q_(k-1) = 0.
    const exmap before = zero_joints(k), all = zero_joints(k + 1);
    matrix parent_rotation = k == 0 ? matrix{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
                                    : at(model.bodies[k].rotation, before);
    matrix parent_origin = k == 0 ? matrix(3, 1) : at(model.bodies[k].origin, before);
    matrix parent_transpose = parent_rotation.transpose();
    matrix rotation = product(parent_transpose, at(b.rotation, before));
    matrix offset = product(parent_transpose, at(b.origin, before).sub(parent_origin));
    LocalTransform X;
    for (int i = 0; i < 9; ++i) X.rotation[i] = bind(rotation(i / 3, i % 3), "E");
    X.offset = bind(column(offset), "r");
    placements_.push_back(X);
    // Body-frame constants: the axis, a point on it, the CM and the CM inertia.
    const matrix R0 = at(b.rotation, all), R0t = R0.transpose(), o0 = at(b.origin, all);
    V3 z = column(product(R0t, at(model.joint_axes[k], all)));
    if (model.joints[k].kind == CoordinateKind::prismatic) {
      axes_.push_back({{0, 0, 0}, z});
    } else {
      V3 p = column(product(R0t, at(model.joint_origins[k], all).sub(o0)));
      V3 pz = cross(p, z);
      for (ex& e : pz) e = e.expand();
      axes_.push_back({z, pz});  // v at the origin of a rotation about (p, z)
    }
    V3 c = column(product(R0t, at(b.com, all).sub(o0)));
    const matrix Ic = product(product(R0t, at(b.inertia, all)), R0);
    BodyInertia I;
    I.m = b.mass;
    I.h = bind(scale(c, b.mass), "mc");
    ex cc = dot(c, c);
    // A = I_c + m (|c|^2 1 - c c^T), about the link-frame origin.
    I.A = {bind((Ic(0, 0) + b.mass * (cc - c[0] * c[0])).expand(), "A"),
           bind((Ic(1, 1) + b.mass * (cc - c[1] * c[1])).expand(), "A"),
           bind((Ic(2, 2) + b.mass * (cc - c[2] * c[2])).expand(), "A"),
           bind((Ic(0, 1) - b.mass * c[0] * c[1]).expand(), "A"),
           bind((Ic(0, 2) - b.mass * c[0] * c[2]).expand(), "A"),
           bind((Ic(1, 2) - b.mass * c[1] * c[2]).expand(), "A")};
    bodies_.push_back(I);
  }
}

// Velocity of the child frame from the parent's: w_c = E^T w_p, v_c = E^T (v_p + w_p x r).
SpatialRecursions::Motion SpatialRecursions::to_child(const LocalTransform& X, const Motion& m) {
  const auto& E = X.rotation;
  auto transpose_times = [&](const V3& a) {
    return V3{E[0] * a[0] + E[3] * a[1] + E[6] * a[2], E[1] * a[0] + E[4] * a[1] + E[7] * a[2],
              E[2] * a[0] + E[5] * a[1] + E[8] * a[2]};
  };
  return {transpose_times(m.w), transpose_times(add(m.v, cross(m.w, X.offset)))};
}

// Force (moment about the child origin, force) to the parent: f_p = E f, n_p = E n + r x f_p.
SpatialRecursions::Motion SpatialRecursions::to_parent(const LocalTransform& X, const Motion& f) {
  const auto& E = X.rotation;
  auto times = [&](const V3& a) {
    return V3{E[0] * a[0] + E[1] * a[1] + E[2] * a[2], E[3] * a[0] + E[4] * a[1] + E[5] * a[2],
              E[6] * a[0] + E[7] * a[1] + E[8] * a[2]};
  };
  V3 force = bind(times(f.v), "fp");
  return {add(times(f.w), cross(X.offset, force)), force};
}

// Spatial inertia about the child origin (child axes) -> about the parent origin (parent axes):
// h' = E h + m r, A' = E A E^T + 2 (r . E h) 1 - (E h) r^T - r (E h)^T + m (|r|^2 1 - r r^T).
SpatialRecursions::BodyInertia SpatialRecursions::to_parent(const LocalTransform& X, const BodyInertia& I) {
  const auto& E = X.rotation;
  const auto& A = I.A;
  const ex Af[9] = {A[0], A[3], A[4], A[3], A[1], A[5], A[4], A[5], A[2]};
  // M = E A (bound), then E A E^T.
  ex M[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) M[i * 3 + j] = bind(E[i * 3] * Af[j] + E[i * 3 + 1] * Af[3 + j] + E[i * 3 + 2] * Af[6 + j], "EA");
  auto rotated = [&](int i, int j) { return M[i * 3] * E[j * 3] + M[i * 3 + 1] * E[j * 3 + 1] + M[i * 3 + 2] * E[j * 3 + 2]; };
  const V3& r = X.offset;
  V3 Eh = bind(V3{E[0] * I.h[0] + E[1] * I.h[1] + E[2] * I.h[2], E[3] * I.h[0] + E[4] * I.h[1] + E[5] * I.h[2],
                  E[6] * I.h[0] + E[7] * I.h[1] + E[8] * I.h[2]},
               "Eh");
  ex rh = bind(dot(r, Eh), "rh");
  ex rr = bind(dot(r, r), "rr");
  auto shift = [&](int i, int j) {
    ex e = -Eh[i] * r[j] - r[i] * Eh[j] - I.m * r[i] * r[j];
    if (i == j) e += 2 * rh + I.m * rr;
    return e;
  };
  BodyInertia P;
  P.m = I.m;
  P.h = add(Eh, scale(r, I.m));
  P.A = {rotated(0, 0) + shift(0, 0), rotated(1, 1) + shift(1, 1), rotated(2, 2) + shift(2, 2),
         rotated(0, 1) + shift(0, 1), rotated(0, 2) + shift(0, 2), rotated(1, 2) + shift(1, 2)};
  return P;
}

SpatialRecursions::Motion SpatialRecursions::apply(const BodyInertia& I, const Motion& s) const {
  const auto& A = I.A;
  V3 Aw = {A[0] * s.w[0] + A[3] * s.w[1] + A[4] * s.w[2], A[3] * s.w[0] + A[1] * s.w[1] + A[5] * s.w[2],
           A[4] * s.w[0] + A[5] * s.w[1] + A[2] * s.w[2]};
  // angular momentum about the origin A w + h x v, linear momentum m v - h x w
  return {add(Aw, cross(I.h, s.v)), sub(scale(s.v, I.m), cross(I.h, s.w))};
}

std::vector<SpatialRecursions::Motion> SpatialRecursions::base_columns() const {
  std::vector<Motion> cols;
  if (base_twist_.empty()) return cols;
  if (model_.geometry == Geometry::planar) {
    cols.push_back({{0, 0, 0}, {1, 0, 0}});
    cols.push_back({{0, 0, 0}, {0, 1, 0}});
    cols.push_back({{0, 0, 1}, {0, 0, 0}});
  } else {
    for (int r = 0; r < 3; ++r) {
      Motion m{{0, 0, 0}, {0, 0, 0}};
      m.v[r] = 1;
      cols.push_back(m);
    }
    for (int r = 0; r < 3; ++r) {
      Motion m{{0, 0, 0}, {0, 0, 0}};
      m.w[r] = 1;
      cols.push_back(m);
    }
  }
  return cols;
}

matrix SpatialRecursions::inertia() {
  const std::size_t n = axes_.size();
  const bool floating = !base_twist_.empty();
  std::vector<Motion> base = base_columns();
  const std::size_t nb = base.size(), dim = nb + n;
  matrix H(static_cast<unsigned>(dim), static_cast<unsigned>(dim));
  // Composite inertia of links j..N in link j's frame, accumulated from the tip (CRBA).
  BodyInertia composite{0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  std::vector<Motion> base_force(n);  // F_j carried down to the base-frame coordinates
  for (std::size_t j = n; j-- > 0;) {
    const BodyInertia& b = bodies_[j + 1];
    composite.m = bind(composite.m + b.m, "Mc");
    composite.h = bind(add(composite.h, b.h), "hc");
    for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b.A[e], "Ac");
    // F = I^c_j s_j, carried to the frames of links j-1, ..., 1: H_ij = s_i . F.
    Motion F = bind(apply(composite, axes_[j]), "F");
    H(nb + j, nb + j) = dot(axes_[j].w, F.w) + dot(axes_[j].v, F.v);
    for (std::size_t i = j; i-- > 0;) {
      F = bind(to_parent(placements_[i + 1], F), "F");
      H(nb + i, nb + j) = H(nb + j, nb + i) = dot(axes_[i].w, F.w) + dot(axes_[i].v, F.v);
    }
    if (floating) base_force[j] = bind(to_parent(placements_[0], F), "F");
    // Composite of links j..N in the parent's frame, for link j-1 (or the base).
    if (j > 0 || floating) {
      BodyInertia moved = to_parent(placements_[j], composite);
      composite.m = moved.m;
      composite.h = bind(moved.h, "hc");
      for (int e = 0; e < 6; ++e) composite.A[e] = bind(moved.A[e], "Ac");
    }
  }
  if (floating) {
    const BodyInertia& b0 = bodies_[0];
    composite.m = bind(composite.m + b0.m, "Mc");
    composite.h = bind(add(composite.h, b0.h), "hc");
    for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b0.A[e], "Ac");
    for (std::size_t a = 0; a < nb; ++a) {
      Motion Fa = apply(composite, base[a]);
      for (std::size_t b = a; b < nb; ++b)
        H(a, b) = H(b, a) = dot(base[b].w, Fa.w) + dot(base[b].v, Fa.v);
      for (std::size_t j = 0; j < n; ++j)
        H(a, nb + j) = H(nb + j, a) = dot(base[a].w, base_force[j].w) + dot(base[a].v, base_force[j].v);
    }
  }
  return H;
}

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
  std::vector<Motion> f(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Motion& s = axes_[k];
    Motion vs{scale(s.w, qd[k]), scale(s.v, qd[k])};
    // Link k's frame: v_k = X_k v_(k-1) + s_k qd_k, a_k = X_k a_(k-1) + v_k x (s_k qd_k) + s_k qdd_k,
    // (w, u) x (w', u') = (w x w', w x u' + u x w').
    Motion v_parent = bind(to_child(placements_[k], v), "vp");
    Motion v_next = bind(Motion{add(v_parent.w, vs.w), add(v_parent.v, vs.v)}, "v");
    Motion a_parent = bind(to_child(placements_[k], a), "ap");
    Motion a_next{add(a_parent.w, add(cross(v_next.w, vs.w), scale(s.w, qdd[k]))),
                  add(a_parent.v, add(add(cross(v_next.w, vs.v), cross(v_next.v, vs.w)), scale(s.v, qdd[k])))};
    a = bind(a_next, "a");
    v = v_next;
    Motion fk = body_force(bodies_[k + 1], v, a);
    if (k < external_wrenches.size() && !external_wrenches[k].empty()) {
      const std::vector<ex>& w = external_wrenches[k];  // (fx, fy, fz, mx, my, mz), link frame
      fk = Motion{sub(fk.w, V3{w[3], w[4], w[5]}), sub(fk.v, V3{w[0], w[1], w[2]})};
    }
    f[k] = bind(fk, "f");
  }
  std::vector<ex> tau(base.size() + n);
  Motion F{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t k = n; k-- > 0;) {
    F = bind(Motion{add(F.w, f[k].w), add(F.v, f[k].v)}, "Fsum");
    tau[base.size() + k] = dot(axes_[k].w, F.w) + dot(axes_[k].v, F.v);
    if (k > 0 || !base.empty()) F = bind(to_parent(placements_[k], F), "Fsum");
  }
  if (!base.empty()) {
    F = Motion{add(F.w, f0.w), add(F.v, f0.v)};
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
  for (std::size_t k = 0; k < n; ++k) {
    const LocalTransform& X = placements_[k];
    const V3& z = axes_[k].w;
    dV = bind(transpose_times(X.rotation, add(dV, U_times(X.offset))), "dV");
    link_dV[k] = dV;
    V3 w_parent = bind(transpose_times(X.rotation, w), "wp");
    w = bind(add(w_parent, scale(z, qd[k])), "w");
    dw = bind(add(transpose_times(X.rotation, dw), add(scale(z, qdd[k]), scale(cross(w_parent, z), qd[k]))), "dw");
    set_U();
    const BodyInertia& I = bodies_[k + 1];
    Motion fk = body_force(I);
    fk.v = U_times(I.h);
    // The last link's U serves only U MS; with a general MS, dw x MS + w x (w x MS) needs three
    // additions fewer (and three multiplications more) than forming U.
    if (k + 1 == n && !I.h[0].is_zero() && !I.h[1].is_zero() && !I.h[2].is_zero())
      fk.v = add(cross(dw, I.h), cross(w, bind(cross(w, I.h), "wh")));
    if (k < external_wrenches.size() && !external_wrenches[k].empty()) {
      const std::vector<ex>& e = external_wrenches[k];  // (fx, fy, fz, mx, my, mz), link frame
      fk = Motion{sub(fk.w, V3{e[3], e[4], e[5]}), sub(fk.v, V3{e[0], e[1], e[2]})};
    }
    f[k] = fk;
  }
  std::vector<ex> tau(base.size() + n);
  Motion total{{0, 0, 0}, {0, 0, 0}};
  ex carried_mass = 0;
  for (std::size_t k = n; k-- > 0;) {
    carried_mass = bind(carried_mass + bodies_[k + 1].m, "Mc");
    total = bind(Motion{add(f[k].w, total.w), add(f[k].v, total.v)}, "nf");
    tau[base.size() + k] = dot(axes_[k].w, total.w);
    if (k == 0 && base.empty()) break;
    if (k > 0 && is_zero(placements_[k].offset)) {
      const auto& E = placements_[k].rotation;
      auto times = [&](const V3& a) {
        return V3{E[0] * a[0] + E[1] * a[1] + E[2] * a[2], E[3] * a[0] + E[4] * a[1] + E[5] * a[2],
                  E[6] * a[0] + E[7] * a[1] + E[8] * a[2]};
      };
      total = bind(Motion{times(total.w), times(total.v)}, "nf");
      continue;
    }
    total.v = bind(add(total.v, scale(link_dV[k], carried_mass)), "nf");
    carried_mass = 0;
    total = bind(to_parent(placements_[k], total), "nf");
  }
  if (!base.empty()) {
    total = Motion{add(total.w, base_force.w), add(total.v, base_force.v)};
    for (std::size_t r = 0; r < base.size(); ++r) tau[r] = dot(base[r].w, total.w) + dot(base[r].v, total.v);
  }
  return tau;
}

SpatialRecursions::ReducedDynamics SpatialRecursions::reduced_dynamics(bool with_inertia, const std::vector<ex>& qd,
                                                                       const std::vector<ex>& qdd) {
  const bool planar = model_.geometry == Geometry::planar;
  const std::size_t n = axes_.size(), nb = base_twist_.size();
  // Rows of a base-frame wrench (the base twist's order) as force f and moment n.
  auto wrench = [&](auto row) {
    if (planar) return std::pair<V3, V3>{V3{row(0), row(1), 0}, V3{0, 0, row(2)}};
    return std::pair<V3, V3>{V3{row(0), row(1), row(2)}, V3{row(3), row(4), row(5)}};
  };
  // Root composite (mass M, first moment h = M c, rotational inertia A about the base origin).
  // With H*, from the full CRBA, whose H_bq columns (the F_j carried to the base, O(n^2)) H*
  // needs anyway; for the forces alone, from the composite recursion, with F_j = I^c_j s_j kept
  // in link j's frame and every base-frame product with H_bq done by an O(n) pass instead.
  matrix Hf;
  ex M;
  V3 h;
  std::array<ex, 6> A;  // xx, yy, zz, xy, xz, yz
  std::vector<Motion> link_force(n);
  if (with_inertia) {
    Hf = inertia();
    M = Hf(0, 0);
    if (planar) {
      h = {Hf(2, 1), -Hf(2, 0), 0};
      A = {0, 0, Hf(2, 2), 0, 0, 0};
    } else {
      h = {Hf(5, 1), -Hf(5, 0), Hf(4, 0)};
      A = {Hf(3, 3), Hf(4, 4), Hf(5, 5), Hf(3, 4), Hf(3, 5), Hf(4, 5)};
    }
  } else {
    BodyInertia composite{0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}};
    for (std::size_t j = n; j-- > 0;) {
      const BodyInertia& b = bodies_[j + 1];
      composite.m = bind(composite.m + b.m, "Mc");
      composite.h = bind(add(composite.h, b.h), "hc");
      for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b.A[e], "Ac");
      link_force[j] = bind(apply(composite, axes_[j]), "F");
      BodyInertia moved = to_parent(placements_[j], composite);
      composite.h = bind(moved.h, "hc");
      for (int e = 0; e < 6; ++e) composite.A[e] = bind(moved.A[e], "Ac");
    }
    const BodyInertia& b0 = bodies_[0];
    M = bind(composite.m + b0.m, "Mc");
    h = bind(add(composite.h, b0.h), "hc");
    for (int e = 0; e < 6; ++e) A[e] = bind(composite.A[e] + b0.A[e], "Ac");
  }
  const ex inverse_mass = bind(1 / M, "iM");
  const V3 c = bind(scale(h, inverse_mass), "cm");
  ReducedDynamics result;
  // I_cm = A - M (|c|^2 1 - c c^T), entrywise A_aa - sum_(b != a) h_b c_b and A_ab + h_a c_b
  // (M c_a c_b = h_a c_b); its L D L^T (planar: the zz entry alone).
  ex l10 = 0, l20 = 0, l21 = 0;
  ex inverse_pivot[3] = {0, 0, 0};
  if (planar) {
    const ex Izz = bind(A[2] - (h[0] * c[0] + h[1] * c[1]), "Icm");
    inverse_pivot[2] = bind(1 / Izz, "iD");
    result.definiteness = {M, A[2], Izz};
  } else {
    const ex Ixx = bind(A[0] - (h[1] * c[1] + h[2] * c[2]), "Icm");
    const ex Iyy = bind(A[1] - (h[0] * c[0] + h[2] * c[2]), "Icm");
    const ex Izz = bind(A[2] - (h[0] * c[0] + h[1] * c[1]), "Icm");
    const ex Ixy = bind(A[3] + h[0] * c[1], "Icm");
    const ex Ixz = bind(A[4] + h[0] * c[2], "Icm");
    const ex Iyz = bind(A[5] + h[1] * c[2], "Icm");
    const ex d0 = Ixx;
    inverse_pivot[0] = bind(1 / d0, "iD");
    l10 = bind(Ixy * inverse_pivot[0], "L");
    l20 = bind(Ixz * inverse_pivot[0], "L");
    const ex d1 = bind(Iyy - l10 * Ixy, "D");
    inverse_pivot[1] = bind(1 / d1, "iD");
    const ex e21 = bind(Iyz - l20 * Ixy, "L");
    l21 = bind(e21 * inverse_pivot[1], "L");
    const ex d2 = bind(Izz - l20 * Ixz - l21 * e21, "D");
    inverse_pivot[2] = bind(1 / d2, "iD");
    result.definiteness = {M, A[0], A[1], A[2], d0, d1, d2};
  }
  // y = L^-1 (n - c x f) and z = D^-1 y: n^T I_cm^-1 n' = y . z'.
  auto reduce = [&](const V3& f, const V3& m) {
    V3 y;
    if (planar) {
      y = {0, 0, bind(m[2] - (c[0] * f[1] - c[1] * f[0]), "y")};
    } else {
      const V3 moment = bind(sub(m, cross(c, f)), "ncm");
      y[0] = moment[0];
      y[1] = bind(moment[1] - l10 * y[0], "y");
      y[2] = bind(moment[2] - l20 * y[0] - l21 * y[1], "y");
    }
    V3 z = bind(V3{y[0] * inverse_pivot[0], y[1] * inverse_pivot[1], y[2] * inverse_pivot[2]}, "z");
    return std::pair<V3, V3>{y, z};
  };
  // H_bb^-1 (f, n) = (x_v, x_w): x_w = L^-T z, x_v = f / M + c x x_w.
  auto solve = [&](const V3& f, const V3& m) {
    const V3 z = reduce(f, m).second;
    V3 xw = z;
    if (!planar) {
      xw[1] = bind(z[1] - l21 * z[2], "xw");
      xw[0] = bind(z[0] - l10 * xw[1] - l20 * z[2], "xw");
    }
    V3 xv = bind(add(scale(f, inverse_mass), cross(c, xw)), "xv");
    if (planar) xv[2] = 0;
    return std::pair<V3, V3>{xv, xw};
  };
  const std::vector<Motion> base = base_columns();
  std::vector<std::pair<V3, V3>> columns;  // (f_j, n_j) = column j of H_bq (with H* only)
  if (with_inertia)
    for (std::size_t j = 0; j < n; ++j) columns.push_back(wrench([&](int r) { return Hf(r, nb + j); }));
  if (with_inertia) {
    result.inertia = matrix(static_cast<unsigned>(n), static_cast<unsigned>(n));
    std::vector<V3> y(n), z(n), g(n);
    for (std::size_t j = 0; j < n; ++j) {
      std::tie(y[j], z[j]) = reduce(columns[j].first, columns[j].second);
      g[j] = bind(scale(columns[j].first, inverse_mass), "g");
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i; j < n; ++j)
        result.inertia(i, j) = result.inertia(j, i) =
            Hf(nb + i, nb + j) - dot(columns[i].first, g[j]) - dot(y[i], z[j]);
  }
  if (!qd.empty()) {
    // Zero momentum: H_bb nu_b + H_bq qd = 0; H_bq qd is the momentum of the joints' motion with
    // the base at rest, sum_j X_j^T F_j qd_j, accumulated from the tip.
    V3 pf{0, 0, 0}, pn{0, 0, 0};
    if (with_inertia) {
      for (std::size_t j = 0; j < n; ++j) {
        pf = add(pf, scale(columns[j].first, qd[j]));
        pn = add(pn, scale(columns[j].second, qd[j]));
      }
    } else {
      Motion momentum{{0, 0, 0}, {0, 0, 0}};
      for (std::size_t j = n; j-- > 0;) {
        momentum = Motion{add(momentum.w, scale(link_force[j].w, qd[j])), add(momentum.v, scale(link_force[j].v, qd[j]))};
        momentum = bind(to_parent(placements_[j], momentum), "pj");
      }
      std::tie(pf, pn) = wrench([&](int r) { return dot(base[r].w, momentum.w) + dot(base[r].v, momentum.v); });
    }
    auto [vv, vw] = solve(bind(pf, "pf"), bind(pn, "pn"));
    base_twist_ = planar ? std::vector<ex>{-vv[0], -vv[1], -vw[2]}
                         : std::vector<ex>{-vv[0], -vv[1], -vv[2], -vw[0], -vw[1], -vw[2]};
    // Accelerations through the pass as well: in Khalil's form qdd only adds z_k qdd_k to dw_k.
    std::vector<ex> rows = newton_euler(qd, qdd.empty() ? std::vector<ex>(n, ex(0)) : qdd);
    auto [w0f, w0n] = wrench([&](int r) { return rows[r]; });
    // a_b = -H_bb^-1 w_0; tau = rows_q + H_bq^T a_b.
    auto [av, aw] = solve(bind(w0f, "w0"), bind(w0n, "w0"));
    if (with_inertia) {
      for (std::size_t j = 0; j < n; ++j)
        result.forces.push_back(rows[nb + j] - dot(columns[j].first, av) - dot(columns[j].second, aw));
    } else {
      // (H_bq^T x)_j = F_j . (X_j x): the base motion x carried out to link j's frame.
      Motion x{aw, av};
      for (std::size_t j = 0; j < n; ++j) {
        x = bind(to_child(placements_[j], x), "xa");
        result.forces.push_back(rows[nb + j] - dot(link_force[j].w, x.w) - dot(link_force[j].v, x.v));
      }
    }
  }
  return result;
}

}  // namespace recoverdyn

namespace recoverdyn {

namespace {
// Binding symbols that occur in e (e is small: bindings keep expressions shallow).
void collect_symbols(const ex& e, const std::map<ex, int, ex_is_less>& index, std::set<int>& found) {
  if (is_a<symbol>(e)) {
    auto it = index.find(e);
    if (it != index.end()) found.insert(it->second);
    return;
  }
  for (std::size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), index, found);
}
}  // namespace

DifferentiatedBindings differentiate_bindings(const Bindings& bindings, const std::vector<ex>& outputs,
                                              const Coordinate& coordinate, const std::string& stem) {
  std::map<ex, int, ex_is_less> index;
  for (std::size_t i = 0; i < bindings.size(); ++i) index.emplace(bindings[i].first, static_cast<int>(i));
  std::vector<ex> derivative(bindings.size(), ex(0));
  DifferentiatedBindings out;
  int counter = 0;
  auto total_derivative = [&](const ex& e) {
    ex d = derivative_along(e, coordinate);  // explicit dependence (c, s, q of this coordinate)
    std::set<int> found;
    collect_symbols(e, index, found);
    for (int j : found) {
      if (derivative[j].is_zero()) continue;
      d += dag_diff(e, ex_to<symbol>(bindings[j].first)) * derivative[j];
    }
    return d;
  };
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    ex d = total_derivative(bindings[i].second);
    if (d.is_zero()) continue;
    if (is_a<numeric>(d) || is_a<symbol>(d)) {
      derivative[i] = d;
      continue;
    }
    symbol s(fmt::format("{}_{}", stem, counter++));
    out.bindings.emplace_back(s, d);
    derivative[i] = s;
  }
  for (const ex& e : outputs) out.outputs.push_back(total_derivative(e));
  return out;
}

}  // namespace recoverdyn
