#include "generator/dynamics/spatial_recursions.hpp"

#include "generator/dynamics/spatial_algebra.hpp"
#include "generator/symbolic/dag_substitution.hpp"

#include <fmt/format.h>

namespace recoverdyn {

using namespace GiNaC;
using namespace spatial;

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

void SpatialRecursions::accumulate(Motion& into, const Motion& m, const std::string& stem) {
  bool empty = true;
  for (const V3* part : {&into.w, &into.v})
    for (const ex& e : *part) empty = empty && e.is_zero();
  into = empty ? m : bind(Motion{add(into.w, m.w), add(into.v, m.v)}, stem);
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
  // The base-frame quantities are deep shared DAGs (link k's rotation is a product of k joint
  // rotations): the substitution visits each node once (GiNaC's subs() walks them as trees,
  // exponential in k), and the exact zeros and ones fold them to a few terms before expand().
  auto at = [](const matrix& M, DagSubstitution& m) {
    matrix R(M.rows(), M.cols());
    for (unsigned i = 0; i < M.rows(); ++i)
      for (unsigned j = 0; j < M.cols(); ++j) R(i, j) = m(M(i, j)).expand();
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
    // Placement in the parent frame: depends on q_k only, read at q_0..q_(k-1) = 0 (the
    // ancestors of a tree's link come first, and the other joints do not move it).
    DagSubstitution before(zero_joints(k)), all(zero_joints(k + 1));
    const int parent = model.parents[k];
    matrix parent_rotation = parent < 0 ? matrix{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}
                                        : at(model.bodies[static_cast<std::size_t>(parent) + 1].rotation, before);
    matrix parent_origin = parent < 0 ? matrix(3, 1) : at(model.bodies[static_cast<std::size_t>(parent) + 1].origin, before);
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
  const std::vector<int>& parent = model_.parents;
  // H_ij = 0 unless one of i, j supports the other: between branches of a fixed base the
  // entries stay exact zeros.
  matrix H(static_cast<unsigned>(dim), static_cast<unsigned>(dim));
  // Composite inertia of the subtree of link j in link j's frame, accumulated from the leaves
  // (CRBA over the parent array): children[k + 1] holds the sum of link k's children's
  // composites carried to its frame ([0]: the base's).
  std::vector<BodyInertia> children(n + 1, BodyInertia{0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}});
  std::vector<Motion> base_force(n);  // F_j carried down to the base-frame coordinates
  BodyInertia composite;
  for (std::size_t j = n; j-- > 0;) {
    const BodyInertia& b = bodies_[j + 1];
    composite = children[j + 1];
    composite.m = bind(composite.m + b.m, "Mc");
    composite.h = bind(add(composite.h, b.h), "hc");
    for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b.A[e], "Ac");
    // F = I^c_j s_j, carried to the frames of j's ancestors: H_ij = s_i . F.
    Motion F = bind(apply(composite, axes_[j]), "F");
    H(nb + j, nb + j) = dot(axes_[j].w, F.w) + dot(axes_[j].v, F.v);
    std::size_t root = j;
    for (int i = parent[j]; i >= 0; i = parent[static_cast<std::size_t>(i)]) {
      F = bind(to_parent(placements_[root], F), "F");
      root = static_cast<std::size_t>(i);
      H(nb + root, nb + j) = H(nb + j, nb + root) = dot(axes_[root].w, F.w) + dot(axes_[root].v, F.v);
    }
    if (floating) base_force[j] = bind(to_parent(placements_[root], F), "F");
    // The subtree's composite in the parent's frame, for the parent (or the base).
    if (parent[j] >= 0 || floating) {
      BodyInertia moved = to_parent(placements_[j], composite);
      BodyInertia& into = children[static_cast<std::size_t>(parent[j] + 1)];
      into.m = into.m + moved.m;
      into.h = bind(add(into.h, moved.h), "hc");
      for (int e = 0; e < 6; ++e) into.A[e] = bind(into.A[e] + moved.A[e], "Ac");
    }
  }
  composite = children[0];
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

}  // namespace recoverdyn
