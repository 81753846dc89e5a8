// The derived models of the paper-1 robots against the closed forms printed in
// Papadopoulos & Dubowsky (1991), Appendix A, compared SYMBOLICALLY: every parameter stays a
// design symbol and the difference must have the exact canonical form 0.
//   (A1)        fixed (inertially held) spacecraft, Fig. 2
//   (A2)-(A4)   free-floating spacecraft, Fig. 3, with D_j = d_0j + d_1j + d_2j for j = 0, 1, 2
//               (the printed A3a says j = 1, 2, but D = D0 + D1 + D2 needs D0; docs/errata.md)
//   (17a, 17b)  the Coriolis/centrifugal terms of the fixed example, as corrected in docs/errata.md
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace recoverdyn;
using GiNaC::ex;

namespace {

std::string robot_path(const std::string& name) { return std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name; }

const GiNaC::symbol& sym(const RobotDescription& robot, const std::string& name) {
  auto it = robot.symbols.find(name);
  if (it == robot.symbols.end()) FAIL("robot " << robot.name << " has no design symbol " << name);
  return it->second;
}

}  // namespace

TEST_CASE("fixed two-link arm: H equals paper 1 eq. (A1) symbolically", "[paper][A1]") {
  const RobotDescription robot = read_robot_description(robot_path("pd1991_fixed_2link.yaml"));
  const SymbolicDynamics d = derive_dynamics(robot);
  REQUIRE(d.dof() == 2);
  const TrigCanonicalizer canon(d.coordinates);
  const ex l1 = sym(robot, "l1"), r1 = sym(robot, "r1"), m1 = sym(robot, "m1"), I1 = sym(robot, "I1");
  const ex l2 = sym(robot, "l2"), m2 = sym(robot, "m2"), I2 = sym(robot, "I2");
  const ex c2 = d.coordinates[1].c, s2 = d.coordinates[1].s;

  // (A1)
  const ex h11 = I1 + m1 * l1 * l1 + m2 * (l1 + r1) * (l1 + r1) + 2 * m2 * l2 * (l1 + r1) * c2 + I2 + m2 * l2 * l2;
  const ex h12 = m2 * l2 * (l1 + r1) * c2 + I2 + m2 * l2 * l2;
  const ex h22 = I2 + m2 * l2 * l2;
  const ex h = m2 * l2 * (l1 + r1) * s2;

  CHECK(canon.is_zero(d.inertia(0, 0) - h11));
  CHECK(canon.is_zero(d.inertia(0, 1) - h12));
  CHECK(canon.is_zero(d.inertia(1, 0) - h12));
  CHECK(canon.is_zero(d.inertia(1, 1) - h22));

  SECTION("q1 is ignorable: H does not depend on q1 (the premise of eqs. 21-22)") {
    const auto& dH_dq1 = d.velocity.inertia_derivative[0];
    for (unsigned i = 0; i < 2; ++i)
      for (unsigned j = 0; j < 2; ++j) CHECK(canon.is_zero(dH_dq1(i, j)));
  }

  SECTION("velocity terms are those of eq. (17), corrected: row 1 -h q2d^2 - 2h q1d q2d, row 2 +h q1d^2") {
    const ex q1d = d.coordinates[0].qd, q2d = d.coordinates[1].qd;
    // Christoffel symbols of the first kind (paper's h_imk): c_122 = c_112 = -h, c_211 = h.
    CHECK(canon.is_zero(d.velocity.christoffel[0][1][1] + h));
    CHECK(canon.is_zero(d.velocity.christoffel[0][0][1] + h));
    CHECK(canon.is_zero(d.velocity.christoffel[1][0][0] - h));
    CHECK(canon.is_zero(d.velocity.bias(0, 0) - (-h * q2d * q2d - 2 * h * q1d * q2d)));
    CHECK(canon.is_zero(d.velocity.bias(1, 0) - h * q1d * q1d));
    // The printed 17a (-2h q2d^2) is not what the Lagrangian gives:
    CHECK_FALSE(canon.is_zero(d.velocity.bias(0, 0) - (-2 * h * q2d * q2d - 2 * h * q1d * q2d)));
  }

  SECTION("eq. (19): the failed-joint inertia -(h11 h22 - h12^2)/h12 has det H = h11 h22 - h12^2 > 0") {
    // det H is a positive polynomial for positive parameters: (I1 + m1 l1^2)(I2 + m2 l2^2) + ...
    // Check its exact form: det = (I1 + m1 l1^2 + m2 (l1+r1)^2)(I2 + m2 l2^2) - m2^2 l2^2 (l1+r1)^2 c2^2.
    const ex det = d.inertia(0, 0) * d.inertia(1, 1) - d.inertia(0, 1) * d.inertia(1, 0);
    const ex expected = (I1 + m1 * l1 * l1 + m2 * (l1 + r1) * (l1 + r1)) * h22 -
                        m2 * m2 * l2 * l2 * (l1 + r1) * (l1 + r1) * c2 * c2;
    CHECK(canon.is_zero(det - expected));
  }
}

TEST_CASE("free-floating two-link arm: H* equals paper 1 eqs. (A2)-(A4) symbolically", "[paper][A2]") {
  const RobotDescription robot = read_robot_description(robot_path("pd1991_free_floating.yaml"));
  const SymbolicDynamics d = derive_dynamics(robot);
  REQUIRE(d.dof() == 2);
  REQUIRE(d.free_floating.has_value());
  const TrigCanonicalizer canon(d.coordinates);
  const ex m0 = sym(robot, "m0"), I0 = sym(robot, "I0"), r0 = sym(robot, "r0");
  const ex l1 = sym(robot, "l1"), r1 = sym(robot, "r1"), m1 = sym(robot, "m1"), I1 = sym(robot, "I1");
  const ex l2 = sym(robot, "l2"), m2 = sym(robot, "m2"), I2 = sym(robot, "I2");
  const ex c1 = d.coordinates[0].c, s1 = d.coordinates[0].s;
  const ex c2 = d.coordinates[1].c, s2 = d.coordinates[1].s;
  const ex M = m0 + m1 + m2;
  const ex c12 = c1 * c2 - s1 * s2;  // cos(q1 + q2)

  // (A4), d_ij symmetric
  const ex d00 = I0 + m0 * (m1 + m2) * r0 * r0 / M;
  const ex d10 = m0 * r0 / M * (l1 * (m1 + m2) + r1 * m2) * c1;
  const ex d20 = m0 * m2 / M * r0 * l2 * c12;
  const ex d11 = I1 + m0 * m1 / M * l1 * l1 + m1 * m2 / M * r1 * r1 + m0 * m2 / M * (l1 + r1) * (l1 + r1);
  const ex d21 = (m1 * m2 / M * r1 * l2 + m0 * m2 / M * l2 * (l1 + r1)) * c2;
  const ex d22 = I2 + m2 * (m0 + m1) / M * l2 * l2;
  const ex d01 = d10, d02 = d20, d12 = d21;
  // (A3a) for j = 0, 1, 2 and (A3b)
  const ex D0 = d00 + d10 + d20, D1 = d01 + d11 + d21, D2 = d02 + d12 + d22;
  const ex D = D0 + D1 + D2;
  // (A2)
  const ex H11 = d11 + 2 * d12 + d22 - (D1 + D2) * (D1 + D2) / D;
  const ex H12 = d12 + d22 - D2 * (D1 + D2) / D;
  const ex H22 = d22 - D2 * D2 / D;

  // Each SECTION reruns the code outside it; keep the (seconds-long) normal() forms inside.
  SECTION("H*_11, H*_12 = H*_21, H*_22 of (A2)") {
    CHECK(canon.is_zero(d.inertia(0, 0) - H11));
    CHECK(canon.is_zero(d.inertia(0, 1) - H12));
    CHECK(canon.is_zero(d.inertia(1, 0) - H12));
    CHECK(canon.is_zero(d.inertia(1, 1) - H22));
  }

  SECTION("A3a read literally (D = D1 + D2, no D0) is not the derived model") {
    CHECK_FALSE(canon.is_zero(d.inertia(1, 1) - (d22 - D2 * D2 / (D1 + D2))));
  }

  SECTION("spacecraft attitude rate from angular momentum: theta0_dot = -((D1+D2) q1d + D2 q2d)/D") {
    const auto& map = d.free_floating->base_angular_map;
    REQUIRE(map.rows() == 1);
    REQUIRE(map.cols() == 2);
    CHECK(canon.is_zero(map(0, 0) + (D1 + D2) / D));
    CHECK(canon.is_zero(map(0, 1) + D2 / D));
    // D is the locked (system) inertia about the system CM (Fig. 3, base frame axes).
    CHECK(canon.is_zero(d.free_floating->locked_inertia(0, 0) - D));
  }
}

TEST_CASE("free-floating arm with l2 = 0: q2 is ignorable (paper 1, Sec. IV and Figs. 6-7)", "[paper][A2]") {
  const RobotDescription robot = read_robot_description(robot_path("pd1991_free_floating_l2zero.yaml"));
  const SymbolicDynamics d = derive_dynamics(robot);
  REQUIRE(d.dof() == 2);
  const TrigCanonicalizer canon(d.coordinates);
  // l2 stays a design symbol in the file (default 0): substitute its value.
  const GiNaC::exmap l2_zero = {{sym(robot, "l2"), 0}};
  REQUIRE(robot.symbol_defaults.at("l2").is_zero());
  // "if l2 is zero, then all d_2i (i = 0, 1, 2) are zero and q2 is ignorable": dH*/dq2 == 0.
  const auto& dH_dq2 = d.velocity.inertia_derivative[1];
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) CHECK(canon.is_zero(dH_dq2(i, j).subs(l2_zero)));
  // ... while q1 is not ignorable (d_10 depends on q1 through cos q1).
  bool depends_on_q1 = false;
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) depends_on_q1 = depends_on_q1 || !canon.is_zero(d.velocity.inertia_derivative[0](i, j).subs(l2_zero));
  CHECK(depends_on_q1);
}
