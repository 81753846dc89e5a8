#include "tests/runtime/hand_kernels.hpp"

#include <cmath>

namespace recoverdyn::test {

using runtime::BaseKind;
using runtime::KernelStatus;
using runtime::KernelTable;

namespace {

// ------------------------------------------------------------------ fixed 2-link, eq. (A1)
const PlanarParameters kTable1{};

struct A1 {
  double h11, h12, h22, h;
};
A1 a1(double q2) {
  const PlanarParameters& p = kTable1;
  const double c = std::cos(q2), L = p.l1 + p.r1;
  A1 e;
  e.h11 = p.I1 + p.m1 * p.l1 * p.l1 + p.m2 * L * L + 2 * p.m2 * p.l2 * L * c + p.I2 + p.m2 * p.l2 * p.l2;
  e.h12 = p.m2 * p.l2 * L * c + p.I2 + p.m2 * p.l2 * p.l2;
  e.h22 = p.I2 + p.m2 * p.l2 * p.l2;
  e.h = p.m2 * p.l2 * L * std::sin(q2);
  return e;
}

void fixed_mass_matrix(const double* q, double* H, const double* /*p*/) {
  A1 e = a1(q[1]);
  H[0] = e.h11;
  H[1] = H[2] = e.h12;
  H[3] = e.h22;
}
// From T = 1/2 qd^T H(q2) qd with dh11/dq2 = -2h, dh12/dq2 = -h (eq. 17 written correctly:
// h11 q1dd + h12 q2dd - h q2d^2 - 2 h q1d q2d = tau1, h21 q1dd + h22 q2dd + h q1d^2 = tau2).
void fixed_bias(const double* q, const double* qd, double* b, const double* /*p*/) {
  A1 e = a1(q[1]);
  b[0] = -e.h * qd[1] * qd[1] - 2 * e.h * qd[0] * qd[1];
  b[1] = e.h * qd[0] * qd[0];
}
double fixed_kinetic_energy(const double* q, const double* qd, const double* /*p*/) {
  A1 e = a1(q[1]);
  return 0.5 * (e.h11 * qd[0] * qd[0] + 2 * e.h12 * qd[0] * qd[1] + e.h22 * qd[1] * qd[1]);
}
void fixed_link_origins(const double* q, double* o, const double* /*p*/) {
  const PlanarParameters& p = kTable1;
  o[0] = o[1] = o[2] = 0;
  o[3] = (p.l1 + p.r1) * std::cos(q[0]);
  o[4] = (p.l1 + p.r1) * std::sin(q[0]);
  o[5] = 0;
}
void fixed_end_effector(const double* q, double* x, const double* /*p*/) {
  const PlanarParameters& p = kTable1;
  x[0] = (p.l1 + p.r1) * std::cos(q[0]) + (p.l2 + p.r2) * std::cos(q[0] + q[1]);
  x[1] = (p.l1 + p.r1) * std::sin(q[0]) + (p.l2 + p.r2) * std::sin(q[0] + q[1]);
  x[2] = 0;
}

const char* const kJointNames[] = {"q1", "q2"};

// ------------------------------------------------------------------ free-floating, (A2)-(A4)
// Forward-mode dual numbers give the exact partial derivatives of the closed form (A2) for
// the Christoffel symbols.
struct Dual {
  double v = 0, d = 0;
};
Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Dual operator*(double a, Dual b) { return {a * b.v, a * b.d}; }
Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
Dual cos(Dual a) { return {std::cos(a.v), -std::sin(a.v) * a.d}; }

template <class S>
void reduced_inertia(const PlanarParameters& p, S q1, S q2, S H[4]) {
  const double M = p.m0 + p.m1 + p.m2;
  const S one{1.0, 0.0};
  const S d00 = (p.I0 + p.m0 * (p.m1 + p.m2) / M * p.r0 * p.r0) * one;
  const S d01 = (p.m0 * p.r0 / M * (p.l1 * (p.m1 + p.m2) + p.r1 * p.m2)) * cos(q1);
  const S d02 = (p.m0 * p.m2 / M * p.r0 * p.l2) * cos(q1 + q2);
  const S d11 = (p.I1 + p.m0 * p.m1 / M * p.l1 * p.l1 + p.m1 * p.m2 / M * p.r1 * p.r1 +
                 p.m0 * p.m2 / M * (p.l1 + p.r1) * (p.l1 + p.r1)) * one;
  const S d12 = (p.m1 * p.m2 / M * p.r1 * p.l2 + p.m0 * p.m2 / M * p.l2 * (p.l1 + p.r1)) * cos(q2);
  const S d22 = (p.I2 + p.m2 * (p.m0 + p.m1) / M * p.l2 * p.l2) * one;
  const S D0 = d00 + d01 + d02, D1 = d01 + d11 + d12, D2 = d02 + d12 + d22;  // (A3a)
  const S D = D0 + D1 + D2;                                                  // (A3b)
  H[0] = d11 + 2.0 * d12 + d22 - (D1 + D2) * (D1 + D2) / D;                  // (A2)
  H[1] = H[2] = d12 + d22 - D2 * (D1 + D2) / D;
  H[3] = d22 - D2 * D2 / D;
}

// theta0_dot = -((D1 + D2) q1d + D2 q2d) / D: zero angular momentum, the momentum conjugate to
// theta0 in the absolute-angle form T = 1/2 sum d_ij phi_i' phi_j' (phi0 = theta0,
// phi1 = theta0 + q1, phi2 = theta0 + q1 + q2) of [6].
double base_rate(const PlanarParameters& p, const double* q, const double* qd) {
  const double M = p.m0 + p.m1 + p.m2;
  const double d00 = p.I0 + p.m0 * (p.m1 + p.m2) / M * p.r0 * p.r0;
  const double d01 = p.m0 * p.r0 / M * (p.l1 * (p.m1 + p.m2) + p.r1 * p.m2) * std::cos(q[0]);
  const double d02 = p.m0 * p.m2 / M * p.r0 * p.l2 * std::cos(q[0] + q[1]);
  const double d11 = p.I1 + p.m0 * p.m1 / M * p.l1 * p.l1 + p.m1 * p.m2 / M * p.r1 * p.r1 +
                     p.m0 * p.m2 / M * (p.l1 + p.r1) * (p.l1 + p.r1);
  const double d12 = (p.m1 * p.m2 / M * p.r1 * p.l2 + p.m0 * p.m2 / M * p.l2 * (p.l1 + p.r1)) * std::cos(q[1]);
  const double d22 = p.I2 + p.m2 * (p.m0 + p.m1) / M * p.l2 * p.l2;
  const double D0 = d00 + d01 + d02, D1 = d01 + d11 + d12, D2 = d02 + d12 + d22, D = D0 + D1 + D2;
  return -((D1 + D2) * qd[0] + D2 * qd[1]) / D;
}

template <bool L2Zero>
struct FreeFloating {
  static PlanarParameters params() { return free_floating_parameters(L2Zero); }
  static void mass_matrix(const double* q, double* H, const double* /*p*/) {
    Dual h[4];
    reduced_inertia(params(), Dual{q[0], 0}, Dual{q[1], 0}, h);
    for (int k = 0; k < 4; ++k) H[k] = h[k].v;
  }
  // b_k = sum_{l,m} dH_km/dq_l qd_l qd_m - 1/2 sum_{l,m} dH_lm/dq_k qd_l qd_m.
  static void bias(const double* q, const double* qd, double* b, const double* /*p*/) {
    double dH[2][4];
    for (int l = 0; l < 2; ++l) {
      Dual h[4];
      reduced_inertia(params(), Dual{q[0], l == 0 ? 1.0 : 0.0}, Dual{q[1], l == 1 ? 1.0 : 0.0}, h);
      for (int k = 0; k < 4; ++k) dH[l][k] = h[k].d;
    }
    for (int k = 0; k < 2; ++k) {
      double v = 0;
      for (int l = 0; l < 2; ++l)
        for (int m = 0; m < 2; ++m) v += dH[l][2 * k + m] * qd[l] * qd[m] - 0.5 * dH[k][2 * l + m] * qd[l] * qd[m];
      b[k] = v;
    }
  }
  static double kinetic_energy(const double* q, const double* qd, const double* /*p*/) {
    double H[4];
    mass_matrix(q, H, nullptr);
    return 0.5 * (H[0] * qd[0] * qd[0] + 2 * H[1] * qd[0] * qd[1] + H[3] * qd[1] * qd[1]);
  }
  // Base CM relative to the system CM, base frame: -(m1 p1 + m2 p2) / M.
  static Eigen::Vector2d base_offset(double q1, double q2) {
    const PlanarParameters p = params();
    const double M = p.m0 + p.m1 + p.m2;
    return -(p.m1 * planar_body(p, 1, q1, q2).com + p.m2 * planar_body(p, 2, q1, q2).com) / M;
  }
  static void base_velocity(const double* q, const double* qd, double* w0, double* v0, const double* /*p*/) {
    const PlanarParameters p = params();
    const double M = p.m0 + p.m1 + p.m2;
    const double w = base_rate(p, q, qd);
    const Eigen::Vector2d r = base_offset(q[0], q[1]);
    const Eigen::Vector2d qdv(qd[0], qd[1]);
    const Eigen::Vector2d rdot =
        -(p.m1 * planar_body(p, 1, q[0], q[1]).jacobian + p.m2 * planar_body(p, 2, q[0], q[1]).jacobian) * qdv / M;
    w0[0] = w;
    v0[0] = -w * r.y() + rdot.x();  // v0 = w x r + r_dot (base axes)
    v0[1] = w * r.x() + rdot.y();
  }
  static void base_cm_from_system_cm(const double* q, double* r, const double* /*p*/) {
    const Eigen::Vector2d o = base_offset(q[0], q[1]);
    r[0] = o.x();
    r[1] = o.y();
    r[2] = 0;
  }
  static void link_origins(const double* q, double* o, const double* /*p*/) {
    const PlanarParameters p = params();
    o[0] = p.r0;
    o[1] = 0;
    o[2] = 0;
    o[3] = p.r0 + (p.l1 + p.r1) * std::cos(q[0]);
    o[4] = (p.l1 + p.r1) * std::sin(q[0]);
    o[5] = 0;
  }
  static void end_effector(const double* q, double* x, const double* /*p*/) {
    const PlanarParameters p = params();
    x[0] = p.r0 + (p.l1 + p.r1) * std::cos(q[0]) + (p.l2 + p.r2) * std::cos(q[0] + q[1]);
    x[1] = (p.l1 + p.r1) * std::sin(q[0]) + (p.l2 + p.r2) * std::sin(q[0] + q[1]);
    x[2] = 0;
  }
  // Full model over (vx, vy, w, q1d, q2d), body by body: body k moves with
  // v + w z x p_k + J_k qd and turns at w + (joint rates up to k).
  static void full_mass_matrix(const double* q, double* H, const double* /*p*/) {
    const PlanarParameters p = params();
    Eigen::Matrix<double, 5, 5, Eigen::RowMajor> F = Eigen::Matrix<double, 5, 5, Eigen::RowMajor>::Zero();
    for (int k = 0; k <= 2; ++k) {
      PlanarBody b = planar_body(p, k, q[0], q[1]);
      Eigen::Matrix<double, 2, 5> Jv = Eigen::Matrix<double, 2, 5>::Zero();
      Jv.block<2, 2>(0, 0).setIdentity();
      Jv(0, 2) = -b.com.y();
      Jv(1, 2) = b.com.x();
      Jv.block<2, 2>(0, 3) = b.jacobian;
      Eigen::Matrix<double, 1, 5> Jw = Eigen::Matrix<double, 1, 5>::Zero();
      Jw(0, 2) = 1;
      Jw.block<1, 2>(0, 3) = b.angular;
      F += b.mass * Jv.transpose() * Jv + b.inertia * Jw.transpose() * Jw;
    }
    Eigen::Map<Eigen::Matrix<double, 5, 5, Eigen::RowMajor>> out(H);
    out = F;
  }
  static const KernelTable& table() {
    static const KernelTable t = [] {
      KernelTable k;
      k.name = L2Zero ? "pd1991_free_floating_l2zero" : "pd1991_free_floating";
      k.dof = 2;
      k.coordinate_names = kJointNames;
      k.planar = true;
      k.base = BaseKind::free_floating;
      k.link_count = 2;
      k.mass_matrix = &mass_matrix;
      k.bias = &bias;
      k.kinetic_energy = &kinetic_energy;
      k.base_velocity = &base_velocity;
      k.link_origins = &link_origins;
      k.end_effector = &end_effector;
      k.base_cm_from_system_cm = &base_cm_from_system_cm;
      k.base_twist_dim = 3;
      k.full_mass_matrix = &full_mass_matrix;
      return k;
    }();
    return t;
  }
};

// ------------------------------------------------------------------ spatial rotor
const RotorParameters kRotor{};
const char* const kRotorNames[] = {"q1"};

Eigen::Matrix3d rotor_inertia() {
  const Eigen::Vector3d& a = kRotor.axis;
  return kRotor.transverse * Eigen::Matrix3d::Identity() + (kRotor.axial - kRotor.transverse) * a * a.transpose();
}
// Reduced inertia: T = 1/2 qd^2 Ia I0 / (I0 + Ia) at zero angular momentum.
void rotor_mass_matrix(const double*, double* H, const double* /*p*/) {
  H[0] = kRotor.axial * kRotor.base_inertia / (kRotor.base_inertia + kRotor.axial);
}
void rotor_bias(const double*, const double*, double* b, const double* /*p*/) { b[0] = 0; }
void rotor_base_velocity(const double*, const double* qd, double* w0, double* v0, const double* /*p*/) {
  for (int k = 0; k < 3; ++k) {
    w0[k] = -kRotor.ratio() * qd[0] * kRotor.axis[k];
    v0[k] = 0;
  }
}
void rotor_zero(const double*, double* r, const double* /*p*/) { r[0] = r[1] = r[2] = 0; }
void rotor_end_effector(const double* q, double* x, const double* /*p*/) {
  // A marker 0.3 m off the axis, turning with the rotor.
  const Eigen::Vector3d e = 0.3 * kRotor.axis.unitOrthogonal();
  const Eigen::Vector3d p = Eigen::AngleAxisd(q[0], kRotor.axis) * e;
  x[0] = p.x();
  x[1] = p.y();
  x[2] = p.z();
}
void rotor_full_mass_matrix(const double*, double* H, const double* /*p*/) {
  Eigen::Matrix<double, 7, 7, Eigen::RowMajor> F = Eigen::Matrix<double, 7, 7, Eigen::RowMajor>::Zero();
  F.block<3, 3>(0, 0) = (kRotor.base_mass + kRotor.mass) * Eigen::Matrix3d::Identity();
  F.block<3, 3>(3, 3) = kRotor.base_inertia * Eigen::Matrix3d::Identity() + rotor_inertia();
  F.block<3, 1>(3, 6) = rotor_inertia() * kRotor.axis;
  F.block<1, 3>(6, 3) = (rotor_inertia() * kRotor.axis).transpose();
  F(6, 6) = kRotor.axis.dot(rotor_inertia() * kRotor.axis);
  Eigen::Map<Eigen::Matrix<double, 7, 7, Eigen::RowMajor>> out(H);
  out = F;
}

}  // namespace

PlanarParameters free_floating_parameters(bool l2_zero) {
  PlanarParameters p;
  if (l2_zero) p.l2 = 0;
  return p;
}

PlanarBody planar_body(const PlanarParameters& p, int k, double q1, double q2) {
  const double c1 = std::cos(q1), s1 = std::sin(q1), c12 = std::cos(q1 + q2), s12 = std::sin(q1 + q2);
  PlanarBody b;
  b.jacobian.setZero();
  b.angular.setZero();
  if (k == 0) {
    b.mass = p.m0;
    b.inertia = p.I0;
    b.com.setZero();
  } else if (k == 1) {
    b.mass = p.m1;
    b.inertia = p.I1;
    b.com = Eigen::Vector2d(p.r0 + p.l1 * c1, p.l1 * s1);
    b.jacobian << -p.l1 * s1, 0, p.l1 * c1, 0;
    b.angular << 1, 0;
  } else {
    const double L = p.l1 + p.r1;
    b.mass = p.m2;
    b.inertia = p.I2;
    b.com = Eigen::Vector2d(p.r0 + L * c1 + p.l2 * c12, L * s1 + p.l2 * s12);
    b.jacobian << -L * s1 - p.l2 * s12, -p.l2 * s12, L * c1 + p.l2 * c12, p.l2 * c12;
    b.angular << 1, 1;
  }
  return b;
}

const KernelTable& fixed_2link_table() {
  static const KernelTable t = [] {
    KernelTable k;
    k.name = "pd1991_fixed_2link";
    k.dof = 2;
    k.coordinate_names = kJointNames;
    k.planar = true;
    k.base = BaseKind::fixed;
    k.link_count = 2;
    k.mass_matrix = &fixed_mass_matrix;
    k.bias = &fixed_bias;
    k.kinetic_energy = &fixed_kinetic_energy;
    k.link_origins = &fixed_link_origins;
    k.end_effector = &fixed_end_effector;
    return k;
  }();
  return t;
}

const KernelTable& free_floating_table() { return FreeFloating<false>::table(); }
const KernelTable& free_floating_l2zero_table() { return FreeFloating<true>::table(); }

const KernelTable& spatial_rotor_table() {
  static const KernelTable t = [] {
    KernelTable k;
    k.name = "test_spatial_rotor";
    k.dof = 1;
    k.coordinate_names = kRotorNames;
    k.planar = false;
    k.base = BaseKind::free_floating;
    k.link_count = 1;
    k.mass_matrix = &rotor_mass_matrix;
    k.bias = &rotor_bias;
    k.base_velocity = &rotor_base_velocity;
    k.link_origins = &rotor_zero;
    k.end_effector = &rotor_end_effector;
    k.base_cm_from_system_cm = &rotor_zero;
    k.base_twist_dim = 6;
    k.full_mass_matrix = &rotor_full_mass_matrix;
    return k;
  }();
  return t;
}

const KernelTable* hand_kernels(const std::string& name) {
  for (const KernelTable* t : {&fixed_2link_table(), &free_floating_table(), &free_floating_l2zero_table(),
                               &spatial_rotor_table()})
    if (name == t->name) return t;
  return nullptr;
}

}  // namespace recoverdyn::test
