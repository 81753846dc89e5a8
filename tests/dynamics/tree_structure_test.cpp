// What the tree's shape alone decides (tests/dynamics/tree_robots.hpp):
//   * on a fixed base, h_ij of two joints neither of which carries the other (different arms,
//     sibling fingers) is exactly zero: no body moves with both, so the Jacobian sum that gives
//     h_ij has no term. The symbolic H entry is GiNaC's zero and the recursions give 0.0;
//   * on a free-floating base the same entries are nonzero: the joints couple through the
//     spacecraft's reaction (the base eliminated by momentum conservation, eqs. A2-A4);
//   * a serial chain written with explicit `parent` fields is the same robot: byte-identical
//     generated code.
#include "tests/dynamics/tree_robots.hpp"

#include "generator/codegen/robot_library.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace recoverdyn;

namespace {

// Is link a an ancestor of link k (or k itself)? From the description's parent array only.
bool carries(const RobotDescription& robot, int a, int k) {
  for (; k >= 0; k = robot.parent(static_cast<std::size_t>(k)))
    if (k == a) return true;
  return false;
}

// Joint pairs (i < j) with neither on the other's path to the base.
std::vector<std::pair<std::size_t, std::size_t>> unrelated_pairs(const RobotDescription& robot) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < robot.links.size(); ++i)
    for (std::size_t j = i + 1; j < robot.links.size(); ++j)
      if (!carries(robot, static_cast<int>(i), static_cast<int>(j)) && !carries(robot, static_cast<int>(j), static_cast<int>(i)))
        out.emplace_back(i, j);
  return out;
}

std::vector<double> state(std::size_t n, double phase) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 0.3 * std::sin(1.7 * static_cast<double>(i) + phase);
  return v;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The description text with `parent:` written out on every link ("base" for the first).
std::string with_explicit_parents(const std::string& yaml) {
  std::istringstream in(yaml);
  std::ostringstream out;
  std::string line, previous = "base";
  while (std::getline(in, line)) {
    out << line << '\n';
    const std::string item = "  - name: ";
    if (line.compare(0, item.size(), item) == 0) {
      out << "    parent: " << previous << '\n';
      previous = line.substr(item.size());
    }
  }
  return out.str();
}

}  // namespace

TEST_CASE("fixed base: H between branches is exactly zero, free-floating: nonzero", "[tree][structure]") {
  for (bool spatial : {false, true}) {
    for (bool free_floating : {false, true}) {
      DYNAMIC_SECTION((spatial ? "spatial" : "planar") << (free_floating ? ", free-floating" : ", fixed")) {
        const RobotDescription robot =
            parse_robot_description(spatial ? testing::spatial_tree_yaml(free_floating) : testing::planar_tree_yaml(free_floating));
        const auto pairs = unrelated_pairs(robot);
        // arm A (with its fingers) against arm B, a3 against the fingers, finger against finger
        REQUIRE(pairs.size() >= 10);
        const SymbolicDynamics d = derive_dynamics(robot, DerivationOptions{false});
        const auto recursive = RecursiveEvaluator(robot).evaluate(state(robot.links.size(), 0.4), state(robot.links.size(), 1.1));
        const double scale = std::abs(recursive.H[0][0]);
        for (const auto& [i, j] : pairs) {
          INFO(robot.links[i].joint_name << " - " << robot.links[j].joint_name);
          const GiNaC::ex hij = d.inertia(static_cast<unsigned>(i), static_cast<unsigned>(j));
          if (!free_floating) {
            CHECK(hij.is_zero());
            CHECK(d.inertia(static_cast<unsigned>(j), static_cast<unsigned>(i)).is_zero());
            CHECK(recursive.H[i][j] == 0.0);
            CHECK(recursive.H[j][i] == 0.0);
          } else {
            CHECK_FALSE(hij.is_zero());
            CHECK(std::abs(recursive.H[i][j]) > 1e-8 * scale);
          }
        }
      }
    }
  }
}

TEST_CASE("a serial chain with explicit parent fields generates byte-identical code", "[tree][codegen]") {
  for (const char* name : {"pd1991_free_floating", "iiwa7_fixed"}) {
    DYNAMIC_SECTION(name) {
      const std::string yaml = read_text(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name + ".yaml");
      const std::string explicit_yaml = with_explicit_parents(yaml);
      REQUIRE(explicit_yaml.find("parent: base") != std::string::npos);
      const RobotDescription serial = parse_robot_description(yaml);
      const RobotDescription explicit_parents = parse_robot_description(explicit_yaml);
      REQUIRE(explicit_parents.links.size() == serial.links.size());
      for (std::size_t k = 0; k < serial.links.size(); ++k) {
        REQUIRE(explicit_parents.links[k].parent.has_value());
        CHECK(explicit_parents.parent(k) == serial.parent(k));
      }
      CHECK_FALSE(explicit_parents.is_tree());
      const std::string label = std::string("robots/") + name + ".yaml";
      const codegen::GeneratedLibrary a = codegen::generate_robot_library(serial, label);
      const codegen::GeneratedLibrary b = codegen::generate_robot_library(explicit_parents, label);
      REQUIRE(a.files.size() == b.files.size());
      REQUIRE(!a.files.empty());
      for (std::size_t f = 0; f < a.files.size(); ++f) {
        INFO(a.files[f].name);
        CHECK(a.files[f].name == b.files[f].name);
        CHECK(a.files[f].content == b.files[f].content);
      }
    }
  }
}
