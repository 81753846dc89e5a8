// Closed-form elimination of a free-floating base through the system CM (SpatialRecursions::
// reduced_dynamics; the equations are in spatial_recursions.hpp).
#include "generator/dynamics/spatial_algebra.hpp"
#include "generator/dynamics/spatial_recursions.hpp"

#include <tuple>

namespace recoverdyn {

using namespace GiNaC;
using namespace spatial;

SpatialRecursions::ReducedDynamics SpatialRecursions::reduced_dynamics(bool with_inertia, const std::vector<ex>& qd,
                                                                       const std::vector<ex>& qdd) {
  const bool planar = model_.geometry == Geometry::planar;
  const std::size_t n = axes_.size(), nb = base_twist_.size();
  const std::vector<int>& parent = model_.parents;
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
    // Over the parent array: children[k + 1] sums link k's children's composites ([0]: the base's).
    std::vector<BodyInertia> children(n + 1, BodyInertia{0, {0, 0, 0}, {0, 0, 0, 0, 0, 0}});
    for (std::size_t j = n; j-- > 0;) {
      const BodyInertia& b = bodies_[j + 1];
      BodyInertia composite = children[j + 1];
      composite.m = bind(composite.m + b.m, "Mc");
      composite.h = bind(add(composite.h, b.h), "hc");
      for (int e = 0; e < 6; ++e) composite.A[e] = bind(composite.A[e] + b.A[e], "Ac");
      link_force[j] = bind(apply(composite, axes_[j]), "F");
      BodyInertia moved = to_parent(placements_[j], composite);
      BodyInertia& into = children[static_cast<std::size_t>(parent[j] + 1)];
      into.m = into.m + composite.m;
      into.h = bind(add(into.h, moved.h), "hc");
      for (int e = 0; e < 6; ++e) into.A[e] = bind(into.A[e] + moved.A[e], "Ac");
    }
    const BodyInertia& composite = children[0];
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
      // children[k + 1]: the momentum of link k's subtrees carried to its frame ([0]: the base's).
      std::vector<Motion> children(n + 1, Motion{{0, 0, 0}, {0, 0, 0}});
      for (std::size_t j = n; j-- > 0;) {
        const Motion& sub_trees = children[j + 1];
        Motion own{add(sub_trees.w, scale(link_force[j].w, qd[j])), add(sub_trees.v, scale(link_force[j].v, qd[j]))};
        Motion moved = bind(to_parent(placements_[j], own), "pj");
        Motion& into = children[static_cast<std::size_t>(parent[j] + 1)];
        into = into.w[0].is_zero() && into.w[1].is_zero() && into.w[2].is_zero() && into.v[0].is_zero() &&
                       into.v[1].is_zero() && into.v[2].is_zero()
                   ? moved
                   : bind(Motion{add(into.w, moved.w), add(into.v, moved.v)}, "pj");
      }
      const Motion& momentum = children[0];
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
      std::vector<Motion> x(n + 1);  // [k + 1]: in link k's frame, [0]: the base's
      x[0] = Motion{aw, av};
      for (std::size_t j = 0; j < n; ++j) {
        x[j + 1] = bind(to_child(placements_[j], x[static_cast<std::size_t>(parent[j] + 1)]), "xa");
        result.forces.push_back(rows[nb + j] - dot(link_force[j].w, x[j + 1].w) - dot(link_force[j].v, x[j + 1].v));
      }
    }
  }
  return result;
}

}  // namespace recoverdyn
