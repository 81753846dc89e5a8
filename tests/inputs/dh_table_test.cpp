// DH tables (standard and Khalil's modified convention) against an independent product of
// homogeneous transforms written here with Eigen, at random joint values; the RX-90's
// link-origin inertial parameters against the parallel-axis theorem.
#include "generator/description/description_reader.hpp"
#include "generator/model/kinematic_model.hpp"
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;

namespace {

Eigen::Matrix4d rot_x(double a) { Eigen::Matrix4d t = Eigen::Matrix4d::Identity(); t.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); return t; }
Eigen::Matrix4d rot_z(double a) { Eigen::Matrix4d t = Eigen::Matrix4d::Identity(); t.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); return t; }
Eigen::Matrix4d trans_x(double d) { Eigen::Matrix4d t = Eigen::Matrix4d::Identity(); t(0, 3) = d; return t; }
Eigen::Matrix4d trans_z(double d) { Eigen::Matrix4d t = Eigen::Matrix4d::Identity(); t(2, 3) = d; return t; }

// Angles that are multiples of pi as pi fractions (exact), the rest as 17-digit decimals.
std::string fmt_number(double v) {
  if (v == M_PI / 2) return "pi/2";
  if (v == -M_PI / 2) return "-pi/2";
  if (v == M_PI / 3) return "pi/3";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

struct Row {
  double alpha, along_x, theta, along_z;
  bool prismatic;
};

// A table with twists that are not quarter turns, offsets and a prismatic joint.
const std::vector<Row> kRows = {{0, 0, 0.3, 0.25, false},        {M_PI / 2, 0.1, 0, 0.05, false},
                                {0, 0.4, -M_PI / 2, 0, false},   {-M_PI / 2, 0.02, 0, 0.3, true},
                                {M_PI / 3, 0, 0.2, 0.15, false}};

std::string table_yaml(const std::string& convention) {
  bool modified = convention == "modified";
  std::string y = "robot: dh_test\ngeometry: spatial\ndh_convention: " + convention + "\nbase: {mode: fixed}\nlinks:\n";
  int j = 1;
  for (const Row& r : kRows) {
    std::string q = "q" + std::to_string(j++);
    std::string theta = r.prismatic ? fmt_number(r.theta) : "{joint: " + q + ", offset: " + fmt_number(r.theta) + "}";
    std::string z = r.prismatic ? "{joint: " + q + ", offset: " + fmt_number(r.along_z) + "}" : fmt_number(r.along_z);
    if (modified)
      y += "  - {dh: {alpha: " + fmt_number(r.alpha) + ", d: " + fmt_number(r.along_x) + ", theta: " + theta + ", r: " + z + "},";
    else
      y += "  - {dh: {theta: " + theta + ", d: " + z + ", a: " + fmt_number(r.along_x) + ", alpha: " + fmt_number(r.alpha) + "},";
    y += " mass: 1, com: [0.01, 0.02, 0.03], inertia: [0.1, 0.1, 0.1, 0, 0, 0]}\n";
  }
  return y + "end_effector: {xyz: [0.05, -0.02, 0.1]}\n";
}

}  // namespace

namespace {

Eigen::Matrix4d numeric_pose(const BodyKinematics& body, const std::vector<Coordinate>& coords, const std::vector<double>& q) {
  GiNaC::exmap at;
  for (std::size_t k = 0; k < coords.size(); ++k) {
    at[coords[k].q] = q[k];
    at[coords[k].c] = std::cos(q[k]);
    at[coords[k].s] = std::sin(q[k]);
  }
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (unsigned i = 0; i < 3; ++i) {
    t(i, 3) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(body.origin(i, 0).subs(at))).to_double();
    for (unsigned j = 0; j < 3; ++j) t(i, j) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(body.rotation(i, j).subs(at))).to_double();
  }
  return t;
}

Eigen::Vector3d numeric_point(const GiNaC::matrix& p, const std::vector<Coordinate>& coords, const std::vector<double>& q) {
  GiNaC::exmap at;
  for (std::size_t k = 0; k < coords.size(); ++k) {
    at[coords[k].q] = q[k];
    at[coords[k].c] = std::cos(q[k]);
    at[coords[k].s] = std::sin(q[k]);
  }
  Eigen::Vector3d v;
  for (unsigned i = 0; i < 3; ++i) v(i) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(p(i, 0).subs(at))).to_double();
  return v;
}

}  // namespace

TEST_CASE("modified DH (Khalil): link frames are Rx(alpha) Tx(d) Rz(theta) Tz(r) products", "[inputs][dh]") {
  RobotDescription robot = parse_robot_description(table_yaml("modified"), "modified.yaml");
  KinematicModel k = build_kinematics(robot);
  std::mt19937 rng(17);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<double> q = random_angles(rng, kRows.size());
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (std::size_t j = 0; j < kRows.size(); ++j) {
      const Row& r = kRows[j];
      double theta = r.theta + (r.prismatic ? 0 : q[j]), z = r.along_z + (r.prismatic ? q[j] : 0);
      t = t * rot_x(r.alpha) * trans_x(r.along_x) * rot_z(theta) * trans_z(z);
      CHECK((numeric_pose(k.bodies[j + 1], k.joints, q) - t).cwiseAbs().maxCoeff() < 1e-12);
    }
    Eigen::Vector3d tool = (t * Eigen::Vector4d(0.05, -0.02, 0.1, 1)).head<3>();
    CHECK((numeric_point(k.end_effector, k.joints, q) - tool).norm() < 1e-12);
  }
}

TEST_CASE("standard DH: frames Rz(theta) Tz(d) Tx(a) Rx(alpha), joint i about z_{i-1}", "[inputs][dh]") {
  RobotDescription robot = parse_robot_description(table_yaml("standard"), "standard.yaml");
  KinematicModel k = build_kinematics(robot);
  std::mt19937 rng(18);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<double> q = random_angles(rng, kRows.size());
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();  // D_{i-1}
    for (std::size_t i = 0; i < kRows.size(); ++i) {
      const Row& r = kRows[i];
      double theta = r.theta + (r.prismatic ? 0 : q[i]), d = r.along_z + (r.prismatic ? q[i] : 0);
      // Joint i moves about / along z of D_{i-1}.
      Eigen::Vector3d axis = numeric_point(k.joint_axes[i], k.joints, q);
      CHECK((axis - t.block<3, 1>(0, 2)).norm() < 1e-12);
      Eigen::Matrix4d d_i = t * rot_z(theta) * trans_z(d) * trans_x(r.along_x) * rot_x(r.alpha);
      // The link's CM was given in D_i: it must sit at D_i * com.
      Eigen::Vector3d com = (d_i * Eigen::Vector4d(0.01, 0.02, 0.03, 1)).head<3>();
      CHECK((numeric_point(k.bodies[i + 1].com, k.joints, q) - com).norm() < 1e-12);
      t = d_i;
    }
    Eigen::Vector3d tool = (t * Eigen::Vector4d(0.05, -0.02, 0.1, 1)).head<3>();
    CHECK((numeric_point(k.end_effector, k.joints, q) - tool).norm() < 1e-12);
  }
}

TEST_CASE("UR5 DH table: the flange pose against the published DH product", "[inputs][dh]") {
  RobotDescription robot = read_robot_description(source_path("robots/ur5.yaml"));
  KinematicModel k = build_kinematics(robot);
  const double a[6] = {0, -0.425, -0.39225, 0, 0, 0}, d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823},
               alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  std::mt19937 rng(5);
  std::vector<double> q = random_angles(rng, 6);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) t = t * rot_z(q[i]) * trans_z(d[i]) * trans_x(a[i]) * rot_x(alpha[i]);
  CHECK((numeric_point(k.end_effector, k.joints, q) - t.block<3, 1>(0, 3)).norm() < 1e-12);
}

TEST_CASE("RX-90: link-origin parameters give CM data by the parallel-axis theorem, positive definite", "[inputs][dh][rx90]") {
  RobotDescription robot = read_robot_description(source_path("robots/rx90_general.yaml"));
  REQUIRE(robot.joint_count() == 6);
  GiNaC::exmap defaults = robot.default_substitution();
  for (std::size_t j = 0; j < 6; ++j) {
    INFO("link " << j + 1);
    const InertialData& in = robot.links[j].inertial;
    std::string n = std::to_string(j + 1);
    auto sym = [&](const std::string& s) { return robot.symbols.at(s + n); };
    // com = (MX, MY, MZ) / M, symbolically.
    CHECK(GiNaC::normal(in.com[0].expr - sym("MX") / sym("M")).is_zero());
    CHECK(GiNaC::normal(in.com[2].expr - sym("MZ") / sym("M")).is_zero());
    // I_O = I_cm + M (|c|^2 1 - c c^T): XX and XY back from the CM form.
    GiNaC::ex c[3] = {in.com[0].expr, in.com[1].expr, in.com[2].expr}, m = in.mass.expr;
    CHECK(GiNaC::normal(in.inertia[0].expr + m * (c[1] * c[1] + c[2] * c[2]) - sym("XX")).is_zero());
    CHECK(GiNaC::normal(in.inertia[3].expr - m * c[0] * c[1] - sym("XY")).is_zero());
    // Positive definite at the defaults (leading principal minors of the CM tensor).
    GiNaC::ex v[6];
    for (int i = 0; i < 6; ++i) v[i] = GiNaC::normal(in.inertia[i].expr.subs(defaults));
    GiNaC::matrix tensor{{v[0], v[3], v[4]}, {v[3], v[1], v[5]}, {v[4], v[5], v[2]}};
    CHECK(GiNaC::ex_to<GiNaC::numeric>(v[0]) > 0);
    CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::normal(v[0] * v[1] - v[3] * v[3])) > 0);
    CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::normal(tensor.determinant())) > 0);
    CHECK(robot.links[j].rotor_inertia.has_value());
    CHECK(robot.links[j].viscous_friction.has_value());
  }
  CHECK(robot.links[5].external_wrench.has_value());
  // Gravity [0, 0, -G3].
  REQUIRE(robot.gravity.has_value());
  CHECK(GiNaC::normal((*robot.gravity)[2].expr + robot.symbols.at("G3")).is_zero());
}

TEST_CASE("RX-90: frame 4 sits RL4 along y3 (alpha4 = -pi/2), frame 3 D3 along x2", "[inputs][dh][rx90]") {
  RobotDescription robot = read_robot_description(source_path("robots/rx90_general.yaml"));
  const auto& p3 = robot.links[2].placement;
  const auto& p4 = robot.links[3].placement;
  CHECK(p3.xyz[0].expr == robot.symbols.at("D3"));
  CHECK(p4.xyz[0].expr.is_zero());
  CHECK(GiNaC::normal(p4.xyz[1].expr - robot.symbols.at("RL4")).is_zero());  // -RL4 sin(-pi/2)
  CHECK(p4.xyz[2].expr.is_zero());
}
