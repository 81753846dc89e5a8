// Real URDF trees against the independent reference dynamics (tests/support/reference_dynamics:
// Newton-Euler over the parent array in doubles, no generator code): the Panda with both fingers
// (a mimic pair imported as independent coordinates, the TCP on the hand as the tip) on a fixed
// base in gravity, and Baxter (head, two arms, two grippers: 19 coordinates) on a fixed base in
// gravity and free-floating. To 1e-10: H, C(q, qd) qd, g(q), the tip; free-floating: the base
// twist of the momentum reduction, with which the momentum of the base and every branch
// vanishes, and the arms couple through the base (H* between the arms is not zero).
#include "generator/description/urdf_reader.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "tests/support/reference_dynamics.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

using namespace recoverdyn;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

std::string source_path(const std::string& relative) { return std::string(RECOVERDYN_SOURCE_DIR) + "/" + relative; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

MatrixXd to_matrix(const std::vector<std::vector<double>>& m) {
  MatrixXd out(static_cast<Eigen::Index>(m.size()), static_cast<Eigen::Index>(m.size()));
  for (std::size_t i = 0; i < m.size(); ++i)
    for (std::size_t j = 0; j < m.size(); ++j) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = m[i][j];
  return out;
}
VectorXd to_vector(const std::vector<double>& v) { return Eigen::Map<const VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }
std::vector<double> to_std(const VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
double relative(const VectorXd& a, const VectorXd& b, double scale) { return (a - b).norm() / std::max({a.norm(), b.norm(), scale}); }

RobotDescription imported(const std::string& relative_path, const char* base_mode, bool gravity,
                          const std::optional<std::string>& tool = {}) {
  UrdfImportOptions options;
  options.mimic = MimicJoints::independent;
  options.base_mode = base_mode;
  options.end_effector_link = tool;
  const std::string path = source_path(relative_path);
  RobotDescription robot = import_urdf(read_text(path), path, options).model;
  const GiNaC::numeric g(-981, 100);
  if (gravity) robot.gravity = Vector3P{Parameter{0, {}, 0}, Parameter{0, {}, 0}, Parameter{g, {}, g}};
  return robot;
}

struct Errors {
  double H = 0, bias = 0, gravity = 0, tip = 0, base_twist = 0, momentum = 0;
};

Errors compare(const RobotDescription& robot, unsigned seed, MatrixXd* coupling = nullptr) {
  const RecursiveEvaluator recursions(robot);
  const reference::ReferenceModel ref(reference::numeric_robot(robot));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.5, 1.5), slide(0, 0.02);
  Errors e;
  for (int state = 0; state < 3; ++state) {
    const Eigen::Index n = static_cast<Eigen::Index>(robot.links.size());
    VectorXd q(n), qd(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      q[i] = robot.links[static_cast<std::size_t>(i)].joint_type == JointType::prismatic ? slide(rng) : angle(rng);
      qd[i] = rate(rng);
    }
    const NumericDynamics gen = recursions.evaluate(to_std(q), to_std(qd));
    const reference::ReferenceDynamics num = ref.evaluate(q, qd);
    const double h = num.H.norm();
    e.H = std::max(e.H, (to_matrix(gen.H) - num.H).norm() / h);
    e.bias = std::max(e.bias, relative(to_vector(gen.bias), num.bias, h * qd.squaredNorm()));
    e.tip = std::max(e.tip, relative(to_vector(gen.end_effector), num.end_effector, 1.0));
    REQUIRE(gen.gravity.has_value() == num.gravity.has_value());
    if (num.gravity) e.gravity = std::max(e.gravity, relative(to_vector(*gen.gravity), *num.gravity, h * 9.81));
    if (robot.base.mode == BaseMode::free_floating) {
      VectorXd twist(6);
      twist << to_vector(*gen.base_linear_velocity), to_vector(*gen.base_angular_velocity);
      e.base_twist = std::max(e.base_twist, relative(twist, num.base_twist, qd.norm()));
      auto [linear, angular] = ref.momentum(q, twist, qd);
      e.momentum = std::max(e.momentum, std::max(linear.norm(), angular.norm()) / (num.full_H.norm() * qd.norm()));
      if (coupling) *coupling = to_matrix(gen.H);
    }
  }
  return e;
}

void check(const Errors& e) {
  CHECK(e.H <= 1e-10);
  CHECK(e.bias <= 1e-10);
  CHECK(e.gravity <= 1e-10);
  CHECK(e.tip <= 1e-10);
  CHECK(e.base_twist <= 1e-10);
  CHECK(e.momentum <= 1e-10);
}

}  // namespace

TEST_CASE("URDF trees agree with the independent reference dynamics", "[inputs][urdf][tree][reference]") {
  SECTION("the Panda with both fingers, fixed base in gravity") {
    RobotDescription panda = imported("tests/data/urdf/panda_fingers.urdf", "fixed", true, std::string("panda_hand_tcp"));
    REQUIRE(panda.joint_count() == 9);
    check(compare(panda, 1601));
  }
  SECTION("Baxter, fixed base in gravity") {
    RobotDescription baxter = imported("tests/data/urdf/baxter.urdf", "fixed", true);
    REQUIRE(baxter.joint_count() == 19);
    check(compare(baxter, 1602));
  }
  SECTION("Baxter, free-floating: the arms couple through the base") {
    RobotDescription baxter = imported("tests/data/urdf/baxter.urdf", "free-floating", false);
    MatrixXd H;
    check(compare(baxter, 1603, &H));
    // right_s0 (coordinate 1) and left_s0 (coordinate 10): no common body, coupled by the base.
    REQUIRE(baxter.links[10].joint_name == "left_s0");
    CHECK(std::abs(H(1, 10)) > 1e-6 * H.norm());
  }
}
