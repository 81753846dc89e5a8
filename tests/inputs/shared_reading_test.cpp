// Robot descriptions and scenarios are read through the same field helpers
// (support/yaml/field_reader.hpp): a complex mapping key ("? [a, b]: 1") is rejected in either
// with the enclosing field's name and the key's line, and every rejection of either reader is
// an InputError, the type the CLI maps to exit status 2.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "runtime/scenario/scenario.hpp"
#include "support/input_error.hpp"
#include "tests/inputs/inputs_support.hpp"
#include "tests/runtime/hand_kernels.hpp"

#include <catch2/catch.hpp>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;

namespace {

// Lines: 1 robot, 2 geometry, 3 base, 4 mode, 5 links, 6 "- name", 7 joint, 8 l, 9 r, 10 m, 11 I
std::string planar_with(const std::string& extra_link_line) {
  return "robot: test_arm\n"
         "geometry: planar\n"
         "base:\n"
         "  mode: fixed\n"
         "links:\n"
         "  - name: link1\n"
         "    joint: q1\n"
         "    l: 0.5\n"
         "    r: 0.5\n"
         "    m: 4\n"
         "    I: 0.333\n" +
         extra_link_line;
}

}  // namespace

TEST_CASE("a complex key in a description names the field and the line", "[inputs][yaml]") {
  for (const std::string& key : {std::string("? [a, b]"), std::string("? {k: v}")}) {
    INFO(key);
    try {
      parse_robot_description(planar_with("    " + key + "\n    : 1\n"), "arm.yaml");
      FAIL("accepted");
    } catch (const DescriptionError& e) {
      CHECK(e.file() == "arm.yaml");
      CHECK(e.line() == 12);
      CHECK(e.field() == "links[0]");
      CHECK_THAT(e.reason(), Catch::Contains("plain name as the key"));
    }
  }
}

TEST_CASE("a value of the wrong YAML type names its field", "[inputs][yaml]") {
  try {
    parse_robot_description(planar_with("    actuated: maybe\n"), "arm.yaml");
    FAIL("accepted");
  } catch (const DescriptionError& e) {
    CHECK(e.line() == 12);
    CHECK(e.field() == "links[0].actuated");
    CHECK(e.reason() == "expected true or false");
  }
  try {
    parse_robot_description("robot: x\ngeometry: [planar]\nbase: {mode: fixed}\nlinks: []\n", "arm.yaml");
    FAIL("accepted");
  } catch (const DescriptionError& e) {
    CHECK(e.line() == 2);
    CHECK(e.field() == "geometry");
  }
}

TEST_CASE("a complex key in a scenario names the field and the line", "[inputs][yaml]") {
  const std::string file = source_path("tests/data/fuzz/scenario/complex_key_in_gains.yaml");
  try {
    runtime::parse_scenario(read_text(file), file, [](const std::string& name) { return test::hand_kernels(name); });
    FAIL("accepted");
  } catch (const runtime::ScenarioError& e) {
    CHECK(e.line() == 8);
    CHECK(e.field() == "controller.kp");
    CHECK_THAT(e.reason(), Catch::Contains("plain name as the key"));
  }
}

TEST_CASE("description and scenario errors are both InputErrors with file:line: field: reason",
          "[inputs][yaml]") {
  const InputError description = DescriptionError("a.yaml", 3, "links[0].m", "mass must not be negative");
  const InputError scenario = runtime::ScenarioError("s.yaml", 4, "duration", "must be positive (got 0)");
  CHECK(std::string(description.what()) == "a.yaml:3: links[0].m: mass must not be negative");
  CHECK(std::string(scenario.what()) == "s.yaml:4: duration: must be positive (got 0)");
  CHECK(std::string(InputError("", 0, "", "the file is empty").what()) == "<input>: the file is empty");
}
