// URDF trees (tests/data/urdf/README.md): the Panda with both fingers (a mimic pair on one hand)
// and Baxter (a head and two 7-dof arms on one torso, a gripper with a mimic pair on each arm)
// import as trees: links depth first in document order with their parents, one end effector per
// leaf, a mimic joint rejected at its line unless held fixed or made independent. The physics is
// checked against what does not depend on the tree code: on a fixed base the bodies of two
// branches never share a joint, so H between branches is exactly zero and each arm's block is
// the H of that arm imported alone as a serial chain (validated against MuJoCo and DART by
// tests/peers); a prismatic finger on a hand has H_ff = its mass; the recursions over the parent
// array agree with the Lagrangian H built from the body Jacobians. A tree exported as URDF (a YAML
// tree with branch mounts and fingers, the Panda's) imports back to the same dynamics.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/overlay.hpp"
#include "generator/description/urdf_reader.hpp"
#include "generator/description/urdf_writer.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "tests/dynamics/tree_robots.hpp"
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sys/wait.h>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;
namespace fs = std::filesystem;

namespace {

const std::string panda = "tests/data/urdf/panda_fingers.urdf";
const std::string baxter = "tests/data/urdf/baxter.urdf";

UrdfImport import_file(const std::string& relative, MimicJoints mimic, const std::optional<std::string>& base_link = {},
                       const std::optional<std::string>& end_effector_link = {}) {
  UrdfImportOptions options;
  options.mimic = mimic;
  options.base_link = base_link;
  options.end_effector_link = end_effector_link;
  return import_urdf(read_text(source_path(relative)), source_path(relative), options);
}

// The description `recoverdyn import` writes, read back by the YAML reader.
RobotDescription through_yaml(const UrdfImport& imported) {
  return parse_robot_description(description_yaml_text(imported, "test"), "<import>");
}

int line_of(const std::string& relative, const std::string& needle) {
  std::string text = read_text(source_path(relative));
  std::size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

std::vector<int> parents(const RobotDescription& robot) {
  std::vector<int> p;
  for (std::size_t k = 0; k < robot.links.size(); ++k) p.push_back(robot.parent(k));
  return p;
}

std::vector<std::string> end_effector_names(const RobotDescription& robot) {
  std::vector<std::string> names;
  for (const auto& e : robot.end_effectors) names.push_back(e.name + "@" + robot.links[static_cast<std::size_t>(e.link)].name);
  return names;
}

std::vector<double> uniform(std::mt19937& rng, std::size_t n, double a) {
  std::uniform_real_distribution<double> u(-a, a);
  std::vector<double> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

double largest(const std::vector<std::vector<double>>& m) {
  double v = 0;
  for (const auto& row : m)
    for (double x : row) v = std::max(v, std::abs(x));
  return v;
}

int run_cli(const std::string& arguments, const fs::path& log) {
  std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments + " > " + log.string() + " 2>&1";
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("URDF: a mimic joint is an error at its line unless the import is told what it becomes",
          "[inputs][urdf][tree]") {
  const int line = line_of(panda, "<joint name=\"panda_finger_joint2\"");
  try {
    import_file(panda, MimicJoints::reject);
    FAIL("accepted");
  } catch (const DescriptionError& e) {
    CHECK(e.line() == line);
    CHECK(e.field() == "joint 'panda_finger_joint2' mimic");
    CHECK_THAT(e.reason(), Catch::Contains("q = 1 panda_finger_joint1 + 0"));
    CHECK_THAT(e.reason(), Catch::Contains("mimic: fixed"));
  }
  fs::path dir = fs::temp_directory_path() / "recoverdyn_urdf_tree";
  fs::create_directories(dir);
  CHECK(run_cli("evaluate " + source_path(panda), dir / "reject.log") == 2);
  std::string text = read_text((dir / "reject.log").string());
  INFO(text);
  CHECK_THAT(text, Catch::Contains("panda_fingers.urdf:" + std::to_string(line) + ": joint 'panda_finger_joint2' mimic:"));
  CHECK_THAT(text, !Catch::Contains("internal error"));
  // The overlay key and the import option choose.
  fs::path overlay = dir / "panda_fingers_independent.yaml";
  std::ofstream(overlay) << "urdf: " << source_path(panda) << "\nmimic: independent\n";
  CHECK(run_cli("evaluate " + overlay.string() + " --q 0,0,0,0,0,0,0,0.01,0.02", dir / "overlay.log") == 0);
  INFO(read_text((dir / "overlay.log").string()));
  CHECK(run_cli("import " + source_path(panda) + " --mimic fixed -o " + (dir / "fixed.yaml").string(), dir / "import.log") == 0);
  CHECK(read_robot_description((dir / "fixed.yaml").string()).joint_count() == 8);
  std::ofstream(overlay) << "urdf: " << source_path(panda) << "\nmimic: sometimes\n";
  CHECK(run_cli("evaluate " + overlay.string(), dir / "bad_overlay.log") == 2);
  CHECK_THAT(read_text((dir / "bad_overlay.log").string()), Catch::Contains(":2: mimic: expected reject, fixed or independent"));
}

TEST_CASE("URDF: the Panda with both fingers is a tree with a leaf per finger", "[inputs][urdf][tree]") {
  UrdfImport tree = import_file(panda, MimicJoints::independent);
  for (const RobotDescription& robot : {tree.model, through_yaml(tree)}) {
    REQUIRE(robot.joint_count() == 9);
    CHECK(robot.is_tree());
    CHECK(parents(robot) == std::vector<int>{-1, 0, 1, 2, 3, 4, 5, 6, 6});  // both fingers on the hand (link 7)
    CHECK(robot.links[8].joint_name == "panda_finger_joint2");
    CHECK(end_effector_names(robot) ==
          std::vector<std::string>{"panda_leftfinger_ee@panda_leftfinger", "panda_rightfinger_ee@panda_rightfinger"});
    CHECK(robot.tip_link == 7);
  }
  // The tool point on the hand, which carries both fingers, is the tip when it is asked for.
  UrdfImport tcp = import_file(panda, MimicJoints::independent, {}, std::string("panda_hand_tcp"));
  for (const RobotDescription& robot : {tcp.model, through_yaml(tcp)}) {
    CHECK(end_effector_names(robot) == std::vector<std::string>{"panda_hand_tcp@panda_link7", "panda_leftfinger_ee@panda_leftfinger",
                                                                "panda_rightfinger_ee@panda_rightfinger"});
    CHECK(robot.tip_link == 6);
    CHECK(robot.tip[2].value == GiNaC::numeric(2104, 10000));  // 0.107 (flange) + 0.1034 (hand to TCP)
  }
  // Held fixed, the second finger is merged into the hand: a serial chain as before.
  UrdfImport fixed = import_file(panda, MimicJoints::fixed);
  CHECK(fixed.model.joint_count() == 8);
  CHECK(!fixed.model.is_tree());
  CHECK(fixed.model.end_effectors.empty());
  CHECK(fixed.model.tip_link == -1);
  CHECK(!fixed.description["links"][7]["parent"].IsDefined());
}

TEST_CASE("URDF: the Panda's finger tree in numbers", "[inputs][urdf][tree]") {
  RobotDescription tree = import_file(panda, MimicJoints::independent).model;
  RobotDescription fixed = import_file(panda, MimicJoints::fixed).model;
  const GiNaC::numeric g(-981, 100);
  tree.gravity = fixed.gravity = Vector3P{Parameter{0, {}, 0}, Parameter{0, {}, 0}, Parameter{g, {}, g}};
  RecursiveEvaluator recursive(tree), serial(fixed);
  SymbolicDynamics lagrangian_model = derive_dynamics(tree, DerivationOptions{false});
  DynamicsEvaluator lagrangian(lagrangian_model);
  std::mt19937 rng(1507);
  for (int state = 0; state < 3; ++state) {
    std::vector<double> q = uniform(rng, 9, 2.5), qd = uniform(rng, 9, 1.0);
    q[7] = 0.01 + 0.01 * state;
    q[8] = 0.02;
    NumericDynamics r = recursive.evaluate(q, qd);
    // Two fingers on one hand: neither moves the other; each slides its own mass.
    CHECK(r.H[7][8] == 0.0);
    CHECK(r.H[8][7] == 0.0);
    CHECK(r.H[7][7] == Approx(0.015).epsilon(1e-14));
    CHECK(r.H[8][8] == Approx(0.015).epsilon(1e-14));
    // The recursions over the parent array and the Lagrangian H from the body Jacobians.
    NumericDynamics l = lagrangian.evaluate(q, qd);
    const double scale = largest(r.H);
    double dH = 0, db = 0, bias_scale = 0;
    for (std::size_t i = 0; i < 9; ++i) {
      for (std::size_t j = 0; j < 9; ++j) dH = std::max(dH, std::abs(r.H[i][j] - l.H[i][j]));
      const double br = r.bias[i] + (*r.gravity)[i], bl = l.bias[i] + (*l.gravity)[i];
      db = std::max(db, std::abs(br - bl));
      bias_scale = std::max(bias_scale, std::abs(bl));
    }
    CHECK(dH <= 1e-12 * scale);
    CHECK(db <= 1e-12 * bias_scale);
    // At q_f2 = 0, qd_f2 = 0 the tree is the chain with the second finger held fixed.
    q[8] = qd[8] = 0;
    r = recursive.evaluate(q, qd);
    NumericDynamics s = serial.evaluate(std::vector<double>(q.begin(), q.begin() + 8), std::vector<double>(qd.begin(), qd.begin() + 8));
    dH = db = 0;
    for (std::size_t i = 0; i < 8; ++i) {
      for (std::size_t j = 0; j < 8; ++j) dH = std::max(dH, std::abs(r.H[i][j] - s.H[i][j]));
      db = std::max(db, std::abs(r.bias[i] + (*r.gravity)[i] - s.bias[i] - (*s.gravity)[i]));
    }
    CHECK(dH <= 1e-13 * scale);
    CHECK(db <= 1e-12 * bias_scale);
  }
}

TEST_CASE("URDF: Baxter, two arms and a head on one torso", "[inputs][urdf][tree]") {
  UrdfImport fixed = import_file(baxter, MimicJoints::fixed);
  UrdfImport independent = import_file(baxter, MimicJoints::independent);
  const std::vector<int> arm{0, 1, 2, 3, 4, 5, 6, 7};  // 7 revolute joints and one finger
  std::vector<int> expected{-1, -1};
  for (int k = 2; k <= 8; ++k) expected.push_back(k - 1);
  expected.push_back(-1);
  for (int k = 10; k <= 16; ++k) expected.push_back(k - 1);
  for (const RobotDescription& robot : {fixed.model, through_yaml(fixed)}) {
    REQUIRE(robot.joint_count() == 17);
    CHECK(parents(robot) == expected);  // head_pan, right arm, left arm, all on the base (the torso)
    CHECK(robot.links[0].joint_name == "head_pan");
    CHECK(robot.links[1].joint_name == "right_s0");
    CHECK(robot.links[8].joint_name == "r_gripper_l_finger_joint");
    CHECK(robot.links[9].joint_name == "left_s0");
    CHECK(end_effector_names(robot) == std::vector<std::string>{"head_ee@head", "r_gripper_l_finger_tip@r_gripper_l_finger",
                                                                "l_gripper_l_finger_tip@l_gripper_l_finger"});
  }
  for (const RobotDescription& robot : {independent.model, through_yaml(independent)}) {
    REQUIRE(robot.joint_count() == 19);
    CHECK(robot.parent(9) == 7);  // the right gripper's second finger, on the wrist's body
    CHECK(robot.parent(18) == 16);
    CHECK(robot.end_effectors.size() == 5);
  }

  // Each arm's block of H and of the bias is the arm imported alone from its mount (serial).
  RecursiveEvaluator tree(fixed.model);
  RecursiveEvaluator right(import_file(baxter, MimicJoints::fixed, std::string("right_arm_mount")).model);
  RecursiveEvaluator left(import_file(baxter, MimicJoints::fixed, std::string("left_arm_mount")).model);
  std::mt19937 rng(1515);
  for (int state = 0; state < 3; ++state) {
    std::vector<double> q = uniform(rng, 17, 2.5), qd = uniform(rng, 17, 1.0);
    q[8] = 0.01;
    q[16] = 0.015;
    NumericDynamics r = tree.evaluate(q, qd);
    const double scale = largest(r.H);
    for (std::size_t i = 0; i < 17; ++i)
      for (std::size_t j = 0; j < 17; ++j) {
        const bool same_branch = (i == 0 && j == 0) || (i >= 1 && i <= 8 && j >= 1 && j <= 8) || (i >= 9 && j >= 9);
        if (!same_branch) CHECK(r.H[i][j] == 0.0);
      }
    for (auto [arm_eval, first] : {std::pair{&right, std::size_t{1}}, std::pair{&left, std::size_t{9}}}) {
      std::vector<double> qa(q.begin() + static_cast<long>(first), q.begin() + static_cast<long>(first + 8));
      std::vector<double> qda(qd.begin() + static_cast<long>(first), qd.begin() + static_cast<long>(first + 8));
      NumericDynamics a = arm_eval->evaluate(qa, qda);
      double dH = 0, db = 0, bias_scale = 0;
      for (int i : arm) {
        for (int j : arm) dH = std::max(dH, std::abs(r.H[first + i][first + j] - a.H[i][j]));
        db = std::max(db, std::abs(r.bias[first + i] - a.bias[i]));
        bias_scale = std::max(bias_scale, std::abs(a.bias[i]));
      }
      CHECK(dH <= 1e-13 * scale);
      CHECK(db <= 1e-12 * bias_scale);
    }
  }
}

TEST_CASE("URDF: a revolute mimic joint held fixed is turned by its offset, exactly", "[inputs][urdf][tree]") {
  // The same body merged through a mimic joint held at its offset and through a fixed joint
  // whose origin carries that turn: identical exact mass properties.
  auto urdf = [](const std::string& second_joint) {
    const std::string inertial = "<inertial><origin xyz='0.2 0.1 0'/><mass value='1.5'/>"
                                 "<inertia ixx='0.01' iyy='0.02' izz='0.025' ixy='0.001' ixz='0' iyz='0'/></inertial>";
    return "<robot name='m'><link name='a'/><link name='b'>" + inertial + "</link><link name='c'>" + inertial +
           "</link><joint name='j1' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
           "<limit effort='1' velocity='1'/></joint>" + second_joint + "</robot>";
  };
  for (const char* offset : {"0.3", "3.141592653589793", "-2.1"}) {
    INFO(offset);
    UrdfImportOptions held;
    held.mimic = MimicJoints::fixed;
    RobotDescription mimic = parse_urdf_description(
        urdf(std::string("<joint name='j2' type='revolute'><parent link='b'/><child link='c'/><origin xyz='0.5 0 0' rpy='0 0 0.5'/>"
                         "<axis xyz='0 1 0'/><limit effort='1' velocity='1'/><mimic joint='j1' multiplier='3' offset='") + offset +
             "'/></joint>"),
        "mimic.urdf", held);
    // Turning about the joint's y axis by the offset after the origin's yaw 0.5: Rz(0.5) Ry(offset).
    RobotDescription fixed = parse_urdf_description(
        urdf(std::string("<joint name='j2' type='fixed'><parent link='b'/><child link='c'/><origin xyz='0.5 0 0' rpy='0 ") + offset +
             " 0.5'/></joint>"),
        "fixed.urdf");
    REQUIRE(mimic.joint_count() == 1);
    const InertialData &m = mimic.links[0].inertial, &f = fixed.links[0].inertial;
    CHECK(m.mass.value == f.mass.value);
    for (int k = 0; k < 3; ++k) CHECK((m.com[k].value - f.com[k].value).is_zero());
    for (int k = 0; k < 6; ++k) CHECK((m.inertia[k].value - f.inertia[k].value).is_zero());
  }
}

namespace {

// `export --urdf` then `import --overlay` of the pair, in memory.
RobotDescription exported_and_imported(const RobotDescription& robot) {
  UrdfExport exported = export_urdf(robot, "tree.urdf");
  REQUIRE(exported.overlay.has_value());
  Overlay overlay = parse_overlay_for(*exported.overlay, "tree.overlay.yaml", "tree.urdf");
  UrdfImport imported = import_with_overlay(overlay, exported.urdf);
  return parse_robot_description_node(imported.description, "tree.overlay.yaml");
}

// H, C qd + g and the tip of two descriptions of one robot whose coordinates may be listed in
// another order (matched by joint name), at random states.
void check_same_dynamics(const RobotDescription& a, const RobotDescription& b, unsigned seed) {
  REQUIRE(a.joint_count() == b.joint_count());
  std::map<std::string, std::size_t> in_b;
  for (std::size_t k = 0; k < b.links.size(); ++k) in_b[b.links[k].joint_name] = k;
  std::vector<std::size_t> to_b;
  for (const auto& link : a.links) {
    REQUIRE(in_b.count(link.joint_name));
    to_b.push_back(in_b[link.joint_name]);
  }
  RecursiveEvaluator ea(a), eb(b);
  std::mt19937 rng(seed);
  const std::size_t n = a.joint_count();
  for (int state = 0; state < 3; ++state) {
    std::vector<double> q = uniform(rng, n, 2.5), qd = uniform(rng, n, 1.0), qb(n), qdb(n);
    for (std::size_t k = 0; k < n; ++k) {
      qb[to_b[k]] = q[k];
      qdb[to_b[k]] = qd[k];
    }
    NumericDynamics ra = ea.evaluate(q, qd), rb = eb.evaluate(qb, qdb);
    const double scale = largest(ra.H);
    double dH = 0, db = 0, bias_scale = 0, dtip = 0;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < n; ++j) dH = std::max(dH, std::abs(ra.H[i][j] - rb.H[to_b[i]][to_b[j]]));
      const double ba = ra.bias[i] + (ra.gravity ? (*ra.gravity)[i] : 0);
      const double bb = rb.bias[to_b[i]] + (rb.gravity ? (*rb.gravity)[to_b[i]] : 0);
      db = std::max(db, std::abs(ba - bb));
      bias_scale = std::max(bias_scale, std::abs(ba));
    }
    for (std::size_t c = 0; c < 3; ++c) dtip = std::max(dtip, std::abs(ra.end_effector[c] - rb.end_effector[c]));
    CHECK(dH <= 1e-12 * scale);
    CHECK(db <= 1e-12 * bias_scale);
    CHECK(dtip <= 1e-12);
  }
}

}  // namespace

TEST_CASE("URDF: a tree exported as URDF imports back to the same dynamics", "[inputs][urdf][tree]") {
  SECTION("a YAML tree: branches on their own mounts, fingers on a middle link") {
    RobotDescription yaml = parse_robot_description(testing::spatial_tree_yaml(false), "spatial_tree.yaml");
    RobotDescription back = exported_and_imported(yaml);
    // Depth first in document order: arm A with the fingers on a2, then arm B.
    std::vector<std::string> joints;
    for (const auto& link : back.links) joints.push_back(link.joint_name);
    CHECK(joints == std::vector<std::string>{"qa1", "qa2", "qa3", "qg1", "qg2", "qb1", "qb2", "qb3"});
    CHECK(parents(back) == std::vector<int>{-1, 0, 1, 1, 1, -1, 5, 6});
    CHECK(end_effector_names(back) == std::vector<std::string>{"arm_a@a3", "finger@g1", "g2_ee@g2", "arm_b@b3"});
    check_same_dynamics(yaml, back, 1521);
  }
  SECTION("the Panda with both fingers and the TCP") {
    RobotDescription panda_tree = import_file(panda, MimicJoints::independent, {}, std::string("panda_hand_tcp")).model;
    RobotDescription back = exported_and_imported(panda_tree);
    CHECK(parents(back) == parents(panda_tree));
    CHECK(end_effector_names(back) == end_effector_names(panda_tree));
    check_same_dynamics(panda_tree, back, 1522);
  }
}

TEST_CASE("URDF: end effector names stay clear of the CSV columns", "[inputs][urdf][tree]") {
  const std::string seed = read_text(source_path("tests/data/fuzz/urdf/tree_two_arms_and_fingers.urdf"));
  for (const auto& [tool, expected] : {std::pair{"joint2", "joint2_ee"}, std::pair{"ee", "ee_ee"}, std::pair{"joint12", "joint12_ee"}}) {
    std::string text = seed;
    for (std::size_t at = text.find("tool_b\""); at != std::string::npos; at = text.find("tool_b\"", at))
      text.replace(at, 6, tool);
    UrdfImport imported = import_urdf(text, "tree.urdf");
    for (const RobotDescription& robot : {imported.model, through_yaml(imported)}) {
      REQUIRE(robot.end_effectors.size() == 3);
      CHECK(robot.end_effectors[2].name == expected);
      CHECK(robot.links[static_cast<std::size_t>(robot.end_effectors[2].link)].name == "b1");
    }
  }
}
