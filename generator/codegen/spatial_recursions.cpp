#include "generator/codegen/spatial_recursions.hpp"

#include "generator/symbolic/dag_derivative.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

namespace recoverdyn::codegen {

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
  for (std::size_t k = 0; k < n; ++k) {
    V3 z = bind(column(model.joint_axes[k]), "axis");
    if (model.joints[k].kind == CoordinateKind::prismatic) {
      axes_.push_back({{0, 0, 0}, z});
    } else {
      V3 p = bind(column(model.joint_origins[k]), "pivot");
      axes_.push_back({z, bind(cross(p, z), "axis")});  // v at the origin of a rotation about (p, z)
    }
  }
  for (std::size_t k = 0; k < model.bodies.size(); ++k) {
    const BodyKinematics& b = model.bodies[k];
    BodyInertia I;
    I.m = b.mass;
    V3 c = bind(column(b.com), "com");
    I.h = bind(scale(c, b.mass), "mc");
    const matrix& Ic = b.inertia;
    ex cc = bind(dot(c, c), "cc");
    // A = I_c + m (|c|^2 1 - c c^T), about the base-frame origin.
    I.A = {bind(Ic(0, 0) + b.mass * (cc - c[0] * c[0]), "A"), bind(Ic(1, 1) + b.mass * (cc - c[1] * c[1]), "A"),
           bind(Ic(2, 2) + b.mass * (cc - c[2] * c[2]), "A"),  bind(Ic(0, 1) - b.mass * c[0] * c[1], "A"),
           bind(Ic(0, 2) - b.mass * c[0] * c[2], "A"),         bind(Ic(1, 2) - b.mass * c[1] * c[2], "A")};
    bodies_.push_back(I);
  }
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
  // Composite inertia of bodies j..N, accumulated from the tip.
  BodyInertia composite{0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}};
  std::vector<Motion> F(n);
  matrix H(static_cast<unsigned>(dim), static_cast<unsigned>(dim));
  for (std::size_t j = n; j-- > 0;) {
    const BodyInertia& b = bodies_[j + 1];
    composite.m = bind(composite.m + b.m, "Mc");
    composite.h = bind(add(composite.h, b.h), "hc");
    for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b.A[e], "Ac");
    F[j] = bind(apply(composite, axes_[j]), "F");
    for (std::size_t i = 0; i <= j; ++i) {
      ex h = dot(axes_[i].w, F[j].w) + dot(axes_[i].v, F[j].v);
      H(nb + i, nb + j) = H(nb + j, nb + i) = h;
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
      for (std::size_t j = 0; j < n; ++j) H(a, nb + j) = H(nb + j, a) = dot(base[a].w, F[j].w) + dot(base[a].v, F[j].v);
    }
  }
  return H;
}

std::vector<ex> SpatialRecursions::newton_euler(const std::vector<ex>& qd, const std::vector<ex>& qdd) {
  const std::size_t n = axes_.size();
  std::vector<Motion> base = base_columns();
  Motion v{{0, 0, 0}, {0, 0, 0}}, a{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t r = 0; r < base.size(); ++r) {
    v.w = add(v.w, scale(base[r].w, base_twist_[r]));
    v.v = add(v.v, scale(base[r].v, base_twist_[r]));
  }
  v = bind(v, "v");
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
    Motion v_next = bind(Motion{add(v.w, vs.w), add(v.v, vs.v)}, "v");
    // a_k = a_(k-1) + v_k x (s_k qd_k) + s_k qdd_k, (w, u) x (w', u') = (w x w', w x u' + u x w')
    Motion a_next{add(a.w, add(cross(v_next.w, vs.w), scale(s.w, qdd[k]))),
                  add(a.v, add(add(cross(v_next.w, vs.v), cross(v_next.v, vs.w)), scale(s.v, qdd[k])))};
    a = bind(a_next, "a");
    v = v_next;
    f[k] = bind(body_force(bodies_[k + 1], v, a), "f");
  }
  std::vector<ex> tau(base.size() + n);
  Motion F{{0, 0, 0}, {0, 0, 0}};
  for (std::size_t k = n; k-- > 0;) {
    F = bind(Motion{add(F.w, f[k].w), add(F.v, f[k].v)}, "Fsum");
    tau[base.size() + k] = dot(axes_[k].w, F.w) + dot(axes_[k].v, F.v);
  }
  if (!base.empty()) {
    F = Motion{add(F.w, f0.w), add(F.v, f0.v)};
    for (std::size_t r = 0; r < base.size(); ++r) tau[r] = dot(base[r].w, F.w) + dot(base[r].v, F.v);
  }
  return tau;
}

}  // namespace recoverdyn::codegen

namespace recoverdyn::codegen {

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

}  // namespace recoverdyn::codegen
