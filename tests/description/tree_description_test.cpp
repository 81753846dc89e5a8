// Kinematic trees in the YAML description: `parent` (default the previous link), a branch's own
// `mount` on the base and named `end_effectors`. The parent array is read exactly, the planar
// mount is an exact rotation (angle pi: joint at -r0, pointing along -x), and every malformed
// tree is rejected with its file, line and field.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/model/kinematic_model.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace recoverdyn;

namespace {

const char* kFile = "tree.yaml";

// Two planar arms on a fixed base; `b1_extra` and `tail` splice fields in. Lines: 1 robot,
// 2 geometry, 3 base, 4 links, 5 a1, 6 a2, 7 b1, 8 b2, 9.. tail
std::string dual(const std::string& b1_extra = "parent: base, mount: {r0: {symbol: rB, value: 0.5}, angle: pi}, ",
                 const std::string& tail = "") {
  return "robot: dual\n"
         "geometry: planar\n"
         "base: {mode: fixed, r0: 0.5}\n"
         "links:\n"
         "  - {name: a1, l: 0.5, r: 0.5, m: 4, I: 0.333}\n"
         "  - {name: a2, l: 0.5, r: 0.5, m: 3, I: 0.25}\n"
         "  - {name: b1, " + b1_extra + "l: 0.5, r: 0.5, m: 4, I: 0.333}\n"
         "  - {name: b2, l: 0.5, r: 0.5, m: 3, I: 0.25}\n" + tail;
}

void check_rejection(const std::string& text, int line, const std::string& field, const std::string& reason_part) {
  try {
    parse_robot_description(text, kFile);
  } catch (const DescriptionError& e) {
    INFO("message: " << e.what());
    CHECK(e.line() == line);
    CHECK(e.field() == field);
    CHECK_THAT(e.reason(), Catch::Contains(reason_part));
    CHECK(std::string(e.what()) == std::string(kFile) + ":" + std::to_string(line) + ": " + field + ": " + e.reason());
    return;
  }
  FAIL("the description was accepted:\n" << text);
}

}  // namespace

TEST_CASE("a tree's parents, branch mount and end effectors are read exactly", "[description][tree]") {
  RobotDescription robot = parse_robot_description(dual("parent: base, mount: {r0: {symbol: rB, value: 0.5}, angle: pi}, ",
                                                        "end_effectors:\n  arm_a: {link: a2}\n  arm_b: {link: b2, xyz: [1/4, 0]}\n"),
                                                   kFile);
  REQUIRE(robot.links.size() == 4);
  CHECK(robot.is_tree());
  CHECK(robot.parent(0) == -1);
  CHECK(robot.parent(1) == 0);
  CHECK(robot.parent(2) == -1);
  CHECK(robot.parent(3) == 2);
  REQUIRE(robot.links[2].mount.has_value());
  // angle pi: cos = -1, sin = 0 exactly; the distance stays the design symbol rB
  const GiNaC::ex x = robot.links[2].mount->xyz[0].expr, y = robot.links[2].mount->xyz[1].expr;
  CHECK((x + robot.symbols.at("rB")).is_zero());
  CHECK(y.is_zero());
  CHECK((robot.links[2].mount->rpy[2].value - GiNaC::Pi).is_zero());
  REQUIRE(robot.end_effectors.size() == 2);
  CHECK(robot.end_effectors[0].name == "arm_a");
  CHECK(robot.end_effectors[0].link == 1);
  CHECK(robot.end_effectors[0].xyz[0].value == GiNaC::numeric(1));  // planar default: the tip, l + r
  CHECK(robot.end_effectors[1].xyz[0].value == GiNaC::numeric(1, 4));
  CHECK(robot.tip_link == 1);  // the first named point is the end_effector

  // The kinematic model: arm B's first joint sits at (-rB, 0); its zero angle points along -x,
  // so its point 1/4 m along b2 is at (-rB - 1 - 1/4, 0) at q = 0. Joints of one arm do not move
  // the other.
  KinematicModel kin = build_kinematics(robot);
  GiNaC::exmap zero;
  for (const auto& q : kin.joints) zero[q.c] = 1, zero[q.s] = 0, zero[q.q] = 0;
  zero[robot.symbols.at("rB")] = GiNaC::numeric(1, 2);
  CHECK((kin.end_effectors[1].position(0, 0).subs(zero) - GiNaC::numeric(-7, 4)).expand().is_zero());
  CHECK(kin.end_effectors[1].position(1, 0).subs(zero).expand().is_zero());
  CHECK((kin.end_effectors[0].position(0, 0).subs(zero) - GiNaC::numeric(5, 2)).expand().is_zero());
  CHECK(kin.supports(0, 1));
  CHECK_FALSE(kin.supports(0, 3));
  CHECK_FALSE(kin.supports(2, 1));
  for (int r = 0; r < 3; ++r) {
    CHECK(kin.end_effectors[1].jacobian(r, 0).is_zero());
    CHECK(kin.end_effectors[1].jacobian(r, 1).is_zero());
  }
}

TEST_CASE("a serial chain is not a tree, with or without explicit parents", "[description][tree]") {
  CHECK_FALSE(parse_robot_description(dual(""), kFile).is_tree());
  CHECK_FALSE(parse_robot_description(dual("parent: a2, "), kFile).is_tree());
  CHECK(parse_robot_description(dual("parent: a1, "), kFile).is_tree());  // two children on a1
}

TEST_CASE("malformed trees are rejected with file, line and field", "[description][tree][bad-input]") {
  check_rejection(dual("parent: b2, "), 7, "links[2].parent", "listed after this link");
  check_rejection(dual("parent: c9, "), 7, "links[2].parent", "no link named 'c9'");
  check_rejection(dual("parent: a1, mount: {r0: 1}, "), 7, "links[2].mount", "only a link on the base");
  check_rejection(dual("parent: base, mount: {r0: 1, angle: {symbol: t, value: 1}}, "), 7, "links[2].mount.angle", "numbers");
  check_rejection(dual("", "end_effectors:\n  tool: {link: z3}\n"), 10, "end_effectors.tool.link", "no link named 'z3'");
  check_rejection(dual("", "end_effectors:\n  a1: {link: a1}\n"), 10, "end_effectors.a1", "also a link name");
  check_rejection(dual("", "end_effectors:\n  ee: {link: a1}\n"), 10, "end_effectors.ee", "primary end effector");
  check_rejection(dual("", "end_effectors:\n  joint2: {link: a1}\n"), 10, "end_effectors.joint2", "CSV columns");
  // a parent link without r cannot place its child
  check_rejection("robot: t\ngeometry: planar\nbase: {mode: fixed}\nlinks:\n  - {name: a1, l: 0.5, m: 4, I: 0.3}\n"
                  "  - {name: a2, l: 0.5, m: 3, I: 0.2}\n  - {name: a3, parent: a1, l: 0.5, m: 3, I: 0.2}\n",
                  5, "links[0].r", "missing required field 'r'");
}
