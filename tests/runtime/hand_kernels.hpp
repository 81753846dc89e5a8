// Hand-written KernelTables for the runtime tests, coded from the paper's closed forms and from
// first principles, independent of the code generator:
//   pd1991_fixed_2link           paper 1 eq. (A1), Table I, inertially fixed spacecraft (Fig. 2)
//   pd1991_free_floating         paper 1 eqs. (A2)-(A4), Table I, free-floating (Fig. 3)
//   pd1991_free_floating_l2zero  the same with l2 = 0 (Figs. 6, 7)
//   test_spatial_rotor           a symmetric rotor on an isotropic free-floating spacecraft, about
//                                a skew axis through the base CM: closed-form attitude
// The free-floating tables also carry a full floating-base mass matrix assembled body by body
// (m J_v^T J_v + I J_w^T J_w), which the tests use as an independent model.
#pragma once

#include "runtime/model/kernel_table.hpp"

#include <Eigen/Dense>

#include <string>

namespace recoverdyn::test {

struct PlanarParameters {
  double m0 = 40, I0 = 6.667, r0 = 0.5;  // Table I, body 0 (spacecraft)
  double l1 = 0.5, r1 = 0.5, m1 = 4, I1 = 0.333;
  double l2 = 0.5, r2 = 0.5, m2 = 3, I2 = 0.250;
};

const runtime::KernelTable& fixed_2link_table();
const runtime::KernelTable& free_floating_table();        // l2 = 0.5
const runtime::KernelTable& free_floating_l2zero_table();  // l2 = 0
const runtime::KernelTable& spatial_rotor_table();

// Lookup by robot name over the tables above (nullptr otherwise).
const runtime::KernelTable* hand_kernels(const std::string& name);

// Parameters of a planar free-floating table (by l2: 0.5 or 0).
PlanarParameters free_floating_parameters(bool l2_zero);

// Body-level quantities of the planar free-floating model, for independent checks: CM of body
// k = 0, 1, 2 relative to the base CM in base axes, its linear Jacobian (2 x 2, base at rest)
// and its absolute angle rate per joint rate.
struct PlanarBody {
  double mass, inertia;
  Eigen::Vector2d com;
  Eigen::Matrix2d jacobian;
  Eigen::RowVector2d angular;
};
PlanarBody planar_body(const PlanarParameters& p, int k, double q1, double q2);

// Rotor data: the axis a (base frame), the inertias, and the base rate ratio k (w0 = -k qd a).
struct RotorParameters {
  Eigen::Vector3d axis{1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0};
  double base_inertia = 10, base_mass = 100, axial = 2, transverse = 1, mass = 5;
  double ratio() const { return axial / (base_inertia + axial); }
};

}  // namespace recoverdyn::test
