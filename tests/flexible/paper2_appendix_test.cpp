// Paper 2 (Nanos & Papadopoulos 2015) structural results checked against the derivation:
// Appendix B/C (the planar 7-dof free-floating inertia matrix built from the printed a_ij*, B5
// equivalent parameters, B6 and B7), the limit m0, I0 -> infinity (33a-33c), the triangularity
// of H_q,theta_m (31a vs 31b) and the decoupling singular set (47).
#include "generator/analysis/decoupling_matrix.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace recoverdyn;
using namespace GiNaC;

namespace {

std::string robot_path(const std::string& name) { return std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name + ".yaml"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("paper 2 Appendix B/C: free-floating H* of the planar flexible arm equals the derivation", "[flexible][paper2]") {
  RobotDescription robot = read_robot_description(robot_path("np2015_flexible_planar"));
  SymbolicDynamics d = derive_dynamics(robot);
  REQUIRE(d.dof() == 4);
  auto S = [&](const char* name) -> ex { return robot.symbols.at(name); };
  const Coordinate &q1 = d.coordinates[0], &q2 = d.coordinates[1];
  // Equivalent link-motor parameters (3a), (3b), (7a), (7b) in their planar form (B5.1-B5.3):
  // rotor i is lumped with link i (both move with joint i's point), rotor i+1's axial inertia
  // rides on link i. The base carries rotor 1's axial inertia and no rotor mass of its own.
  ex m0 = S("m0"), m1 = S("m1") + S("mm1"), m2 = S("m2") + S("mm2");
  ex l1 = S("m1") / (S("m1") + S("mm1")) * S("l1"), r1 = S("r1") + S("mm1") / (S("m1") + S("mm1")) * S("l1");
  ex l2 = S("m2") / (S("m2") + S("mm2")) * S("l2");
  ex r0 = S("r0");
  ex I0 = S("I0") + S("Im1");
  ex I1 = S("I1") + S("Im2") + S("m1") * S("mm1") / (S("m1") + S("mm1")) * S("l1") * S("l1");
  ex I2 = S("I2") + S("m2") * S("mm2") / (S("m2") + S("mm2")) * S("l2") * S("l2");
  ex M = m0 + m1 + m2;
  // (B4.1)-(B4.6)
  ex a00 = I0 + m0 * (m1 + m2) * r0 * r0 / M;
  ex a10 = m0 * r0 * (l1 * (m1 + m2) + r1 * m2) / M;
  ex a20 = m0 * m2 * r0 * l2 / M;
  ex a11 = I1 + (m0 * m1 * l1 * l1 + m1 * m2 * r1 * r1) / M + m0 * m2 * pow(l1 + r1, 2) / M;
  ex a21 = m2 * l2 * (m1 * r1 + m0 * (l1 + r1)) / M;
  ex a22 = I2 + m2 * (m0 + m1) * l2 * l2 / M;
  // (B3.x), cos(q1 + q2) = c1 c2 - s1 s2
  ex c12 = q1.c * q2.c - q1.s * q2.s;
  ex d00 = a00, d10 = a10 * q1.c, d20 = a20 * c12, d11 = a11, d21 = a21 * q2.c, d22 = a22;
  ex D0 = d00 + d10 + d20, D1 = d10 + d11 + d21, D2 = d20 + d21 + d22, D = D0 + D1 + D2;  // (B1), (B2.x)
  ex nI1 = S("n1") * S("Im1"), nI2 = S("n2") * S("Im2");
  matrix D_theta{{D1 + D2, D2, nI1, nI2}};  // (B6)
  matrix D_theta_theta{{d11 + 2 * d21 + d22, d21 + d22, 0, nI2},
                       {d21 + d22, d22, 0, 0},
                       {0, 0, S("n1") * nI1, 0},
                       {nI2, 0, 0, S("n2") * nI2}};  // (B7)
  TrigCanonicalizer canon(d.coordinates);
  exmap values = robot.default_substitution();
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) {
      ex printed = D_theta_theta(i, j) - D_theta(0, i) * D_theta(0, j) / D;  // (24a), (C1)-(C3)
      INFO("H*(" << i << "," << j << ")");
      CHECK(canon.is_zero((printed - d.inertia(i, j)).subs(values)));
    }
  // (47): det A = 0 exactly on 0D2* = a20 cos(q1+q2) + a21 cos q2 + a22 = 0.
  DecouplingAnalysis dec = analyze_decoupling(d);
  REQUIRE(dec.a20);
  CHECK(canon.is_zero((*dec.a20 - a20).subs(values)));
  CHECK(canon.is_zero((*dec.a21 - a21).subs(values)));
  CHECK(canon.is_zero((*dec.a22 - a22).subs(values)));
  // det H_q,theta_m = n1 n2 Im1 Im2 0D2* / 0D*: zero exactly where 0D2* is.
  CHECK(canon.is_zero((dec.structure.coupling_block.determinant() - nI1 * nI2 * D2 / D).subs(values)));
  CHECK_FALSE(dec.structure.coupling_strictly_upper_triangular);  // (31b)
}

TEST_CASE("paper 2 eqs. 32-33: m0, I0 -> infinity gives the fixed-base flexible-joint matrices", "[flexible][paper2]") {
  // Scale the spacecraft's mass and inertia by K and take K -> infinity exactly: every entry is a
  // ratio of polynomials in K of equal degree, whose limit is the ratio of leading coefficients.
  std::string text = read_text(robot_path("np2015_flexible_planar"));
  RobotDescription floating = parse_robot_description(text, "np2015_flexible_planar.yaml");
  RobotDescription fixed = parse_robot_description(replace_all(text, "mode: free-floating", "mode: fixed"), "fixed.yaml");
  SymbolicDynamics df = derive_dynamics(floating), dx = derive_dynamics(fixed);
  symbol K("K");
  exmap scale = floating.default_substitution();
  scale[floating.symbols.at("m0")] = K * floating.symbol_defaults.at("m0");
  scale[floating.symbols.at("I0")] = K * floating.symbol_defaults.at("I0");
  TrigCanonicalizer canon(df.coordinates);
  std::vector<Coordinate> fixed_coordinates = dx.coordinates;
  TrigCanonicalizer canon_fixed(fixed_coordinates);
  exmap same_symbols;  // the fixed model's coordinate symbols -> the floating model's
  for (std::size_t i = 0; i < df.coordinates.size(); ++i) {
    same_symbols[dx.coordinates[i].c] = df.coordinates[i].c;
    same_symbols[dx.coordinates[i].s] = df.coordinates[i].s;
  }
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = i; j < 4; ++j) {
      ex e = canon.canonical(df.inertia(i, j).subs(scale));
      ex nd = e.numer_denom();
      ex num = nd.op(0).expand(), den = nd.op(1).expand();
      int degree = den.degree(K);
      REQUIRE(num.degree(K) <= degree);
      ex limit = num.coeff(K, degree) / den.coeff(K, degree);
      ex expected = dx.inertia(i, j).subs(fixed.default_substitution()).subs(same_symbols);
      INFO("entry (" << i << "," << j << "): limit " << limit << " vs fixed " << expected);
      CHECK(canon.is_zero(limit - expected));
    }
  // (33b): the fixed-base coupling block is strictly upper triangular (31a).
  CHECK(flexible_structure(dx).coupling_strictly_upper_triangular);
}

TEST_CASE("reduced (Spong) motor model drops the link-rotor inertial coupling", "[flexible]") {
  std::string text = replace_all(read_text(robot_path("np2015_flexible_planar")), "motor_model: complete", "motor_model: reduced");
  RobotDescription fixed = parse_robot_description(replace_all(text, "mode: free-floating", "mode: fixed"), "reduced.yaml");
  SymbolicDynamics d = derive_dynamics(fixed);
  FlexibleStructure s = flexible_structure(d);
  TrigCanonicalizer canon(d.coordinates);
  for (unsigned i = 0; i < 2; ++i)
    for (unsigned j = 0; j < 2; ++j) CHECK(canon.is_zero(s.coupling_block(i, j)));
  // rotor kinetic energy 1/2 n^2 Im theta_m_dot^2 only
  CHECK(canon.is_zero(s.motor_block(0, 0) - pow(fixed.symbols.at("n1"), 2) * fixed.symbols.at("Im1")));
}
