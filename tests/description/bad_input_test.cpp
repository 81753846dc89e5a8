// Every rejected description names the file, the line, the field and the reason
// (DescriptionError), and the CLI turns it into "file:line: field: reason" on stderr with exit
// status 2 and nothing on stdout. Numbers are exact: decimal text is read as a rational.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/exact_number.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace recoverdyn;

namespace {

const char* kFile = "bad_robot.yaml";

// A valid planar description; tests splice one defect into it. Line numbers (1-based):
//  1 robot, 2 geometry, 3 base, 4 mode, 5 links, 6 "- name: link1", 7 joint, 8 l, 9 r, 10 m, 11 I,
//  12 "- name: link2", 13 joint, 14 l, 15 r, 16 m, 17 I
std::string planar(const std::string& link1_extra = "", const std::string& link1_m = "4") {
  return "robot: test_arm\n"
         "geometry: planar\n"
         "base:\n"
         "  mode: fixed\n"
         "links:\n"
         "  - name: link1\n"
         "    joint: q1\n"
         "    l: {symbol: l1, value: 0.5}\n"
         "    r: 0.5\n"
         "    m: " + link1_m + "\n"
         "    I: 0.333\n" + link1_extra +
         "  - name: link2\n"
         "    joint: q2\n"
         "    l: 0.5\n"
         "    r: 0.5\n"
         "    m: 3\n"
         "    I: 0.25\n";
}

// A valid spatial one-link description with a joint axis and an inertia to vary.
// Lines: 1 robot, 2 geometry, 3 base, 4 mode, 5 links, 6 "- name", 7 joint, 8 mass, 9 com, 10 inertia
std::string spatial(const std::string& axis, const std::string& inertia, const std::string& mass = "2") {
  return "robot: test_arm\n"
         "geometry: spatial\n"
         "base:\n"
         "  mode: fixed\n"
         "links:\n"
         "  - name: link1\n"
         "    joint: {name: q1, type: revolute, xyz: [0, 0, 0.1], rpy: [0, 0, 0], axis: " + axis + "}\n"
         "    mass: " + mass + "\n"
         "    com: [0, 0, 0.2]\n"
         "    inertia: " + inertia + "\n";
}

struct Rejection {
  std::string file, field, reason, message;
  int line = -1;
};

Rejection rejection_of(const std::string& text) {
  try {
    parse_robot_description(text, kFile);
  } catch (const DescriptionError& e) {
    return Rejection{e.file(), e.field(), e.reason(), e.what(), e.line()};
  }
  FAIL("the description was accepted:\n" << text);
  return {};
}

void check_rejection(const std::string& text, int line, const std::string& field, const std::string& reason_part) {
  Rejection r = rejection_of(text);
  INFO("message: " << r.message);
  CHECK(r.file == kFile);
  CHECK(r.line == line);
  CHECK(r.field == field);
  CHECK_THAT(r.reason, Catch::Contains(reason_part));
  // what() is the CLI's "file:line: field: reason"
  CHECK(r.message == std::string(kFile) + ":" + std::to_string(line) + ": " + field + ": " + r.reason);
}

}  // namespace

TEST_CASE("the template descriptions are valid", "[description][bad-input]") {
  CHECK_NOTHROW(parse_robot_description(planar(), kFile));
  CHECK_NOTHROW(parse_robot_description(spatial("[0, 0, 1]", "[0.1, 0.1, 0.05, 0, 0, 0]"), kFile));
}

TEST_CASE("unknown key", "[description][bad-input]") {
  check_rejection(planar("    colour: red\n"), 12, "links[0].colour", "unknown key 'colour'");
  check_rejection("robot: a\ngeometry: planar\nwheels: 4\n", 3, "wheels", "unknown key 'wheels'");
}

TEST_CASE("missing field", "[description][bad-input]") {
  std::string text = planar();
  text.replace(text.find("    m: 4\n"), 9, "");  // link 1 without its mass
  check_rejection(text, 6, "links[0].m", "missing required field 'm'");
  // top-level fields are reported at the document's first line
  check_rejection("robot: a\ngeometry: planar\nlinks:\n  - {l: 1, m: 1, I: 1}\n", 1, "base",
                  "missing required field 'base'");
  check_rejection("robot: a\ngeometry: planar\nbase:\n  mode: fixed\n", 1, "links", "missing required field 'links'");
}

TEST_CASE("negative mass", "[description][bad-input]") {
  check_rejection(planar("", "-4"), 10, "links[0].m", "mass must not be negative");
  check_rejection(spatial("[0, 0, 1]", "[0.1, 0.1, 0.05, 0, 0, 0]", "-0.5"), 8, "links[0].mass",
                  "mass must not be negative");
  // a symbol's default counts too
  check_rejection(planar("", "{symbol: m1, value: -1/2}"), 10, "links[0].m", "mass must not be negative");
}

TEST_CASE("inertia tensor not positive definite", "[description][bad-input]") {
  check_rejection(spatial("[0, 0, 1]", "[0.1, 0.1, -0.05, 0, 0, 0]"), 10, "links[0].inertia",
                  "not positive definite");
  // positive diagonal, but the product ixy makes it indefinite
  check_rejection(spatial("[0, 0, 1]", "[0.1, 0.1, 0.15, 0.2, 0, 0]"), 10, "links[0].inertia",
                  "not positive definite");
}

TEST_CASE("inertia tensor violating the triangle inequality", "[description][bad-input]") {
  // izz = 0.3 > ixx + iyy = 0.2: positive definite, but no mass distribution has it.
  check_rejection(spatial("[0, 0, 1]", "[0.1, 0.1, 0.3, 0, 0, 0]"), 10, "links[0].inertia",
                  "triangle inequality");
  // the boundary (a thin plate: izz = ixx + iyy) is physical
  CHECK_NOTHROW(parse_robot_description(spatial("[0, 0, 1]", "[0.1, 0.1, 0.2, 0, 0, 0]"), kFile));
}

TEST_CASE("zero-length chain", "[description][bad-input]") {
  check_rejection("robot: a\ngeometry: planar\nbase:\n  mode: fixed\nlinks: []\n", 5, "links",
                  "zero-length chain");
}

TEST_CASE("a symbol defined twice", "[description][bad-input]") {
  std::string text = planar();
  text.replace(text.find("    l: 0.5\n"), 11, "    l: {symbol: l1, value: 0.4}\n");  // link 2 reuses l1
  check_rejection(text, 14, "links[1].l.symbol", "symbol 'l1' is defined twice");
}

TEST_CASE("joint axis: non-unit and zero", "[description][bad-input]") {
  check_rejection(spatial("[0, 0, 2]", "[0.1, 0.1, 0.05, 0, 0, 0]"), 7, "links[0].joint.axis",
                  "must be a unit vector (its squared norm is 4)");
  check_rejection(spatial("[0.6, 0.6, 0]", "[0.1, 0.1, 0.05, 0, 0, 0]"), 7, "links[0].joint.axis",
                  "must be a unit vector (its squared norm is 18/25)");
  check_rejection(spatial("[0, 0, 0]", "[0.1, 0.1, 0.05, 0, 0, 0]"), 7, "links[0].joint.axis", "zero vector");
  // exact rational unit vectors are fine
  CHECK_NOTHROW(parse_robot_description(spatial("[0.6, 0, 0.8]", "[0.1, 0.1, 0.05, 0, 0, 0]"), kFile));
}

TEST_CASE("planar description with 3-D data", "[description][bad-input]") {
  check_rejection(planar("    com: [0.5, 0, 0]\n"), 12, "links[0].com", "3-D data in a planar description");
  check_rejection(planar("    inertia: [1, 1, 1, 0, 0, 0]\n"), 12, "links[0].inertia", "3-D data in a planar description");
  std::string with_xyz = planar();
  with_xyz.replace(with_xyz.find("    joint: q1\n"), 14, "    joint: {name: q1, xyz: [0, 0, 1]}\n");
  check_rejection(with_xyz, 7, "links[0].joint.xyz", "3-D data in a planar description");
  std::string vector_inertia = planar();
  vector_inertia.replace(vector_inertia.find("    I: 0.333\n"), 13, "    I: [1, 2, 3]\n");
  check_rejection(vector_inertia, 11, "links[0].I", "3-D data in a planar description");
}

TEST_CASE("malformed number", "[description][bad-input]") {
  check_rejection(planar("", "4..5"), 10, "links[0].m", "'4..5' is not a number");
  check_rejection(planar("", "1/0"), 10, "links[0].m", "'1/0' is not a number");
  check_rejection(planar("", "2*e"), 10, "links[0].m", "is not a number");
}

TEST_CASE("invalid YAML", "[description][bad-input]") {
  // unterminated flow sequence: the error is reported where the parser gives up
  Rejection r = rejection_of("robot: a\ngeometry: planar\nlinks: [\n  {m: 1\n");
  CHECK(r.file == kFile);
  CHECK(r.line > 0);
  CHECK(r.field.empty());
  CHECK_THAT(r.reason, Catch::Contains("not valid YAML"));
  // a mis-indented key on line 5 and a stray bracket on line 3
  Rejection indent = rejection_of("robot: a\ngeometry: planar\nbase:\n  mode: fixed\n bad: 1\n");
  CHECK(indent.line == 5);
  CHECK_THAT(indent.reason, Catch::Contains("not valid YAML"));
  CHECK(rejection_of("robot: a\ngeometry: planar\nbase: ]\n").line == 3);
}

TEST_CASE("decimals are read exactly", "[description][exact]") {
  using GiNaC::ex;
  using GiNaC::numeric;
  auto exact = [](const std::string& text) {
    auto v = parse_exact_number(text);
    REQUIRE(v.has_value());
    return *v;
  };
  CHECK((exact("0.333") - numeric(333, 1000)).is_zero());
  CHECK((exact("6.667") - numeric(6667, 1000)).is_zero());
  CHECK((exact("7.3e3") - numeric(7300)).is_zero());
  CHECK((exact("2.5E-2") - numeric(1, 40)).is_zero());
  CHECK((exact("1/3") - numeric(1, 3)).is_zero());
  CHECK((exact("pi/2") - GiNaC::Pi / 2).is_zero());
  CHECK((exact("-3*pi/4") + 3 * GiNaC::Pi / 4).is_zero());
  // 0.333 is not the double 0.333 (which is not 333/1000)
  CHECK_FALSE((exact("0.333") - numeric(0.333)).is_zero());
  CHECK_FALSE(parse_exact_number("0.3.3").has_value());
  CHECK_FALSE(parse_exact_number("pi/").has_value());
  CHECK_FALSE(parse_exact_number("1/").has_value());

  // in a description: Table I's I1 = 0.333 and I0 = 6.667 stay exact rationals
  RobotDescription robot = parse_robot_description(planar(), kFile);
  CHECK((robot.links[0].inertial.inertia[2].value - numeric(333, 1000)).is_zero());
  CHECK((robot.symbol_defaults.at("l1") - numeric(1, 2)).is_zero());
  // a URDF-style decimal right angle becomes exactly pi/2
  CHECK((snap_angle_to_pi_multiple(numeric("1.5707963267948966")) - GiNaC::Pi / 2).is_zero());
  CHECK((snap_angle_to_pi_multiple(numeric("0.3")) - numeric(3, 10)).is_zero());
}

TEST_CASE("CLI: a bad description exits with status 2, file:line: on stderr, nothing on stdout",
          "[description][cli]") {
  namespace fs = std::filesystem;
  const fs::path cli = fs::path(RECOVERDYN_BINARY_DIR) / "recoverdyn";
  INFO("build the recoverdyn target first: " << cli.string());
  REQUIRE(fs::exists(cli));
  const fs::path bad = fs::path(RECOVERDYN_SOURCE_DIR) / "tests/data/bad_robots/negative_mass.yaml";
  REQUIRE(fs::exists(bad));
  const fs::path dir = fs::temp_directory_path() /
                       ("recoverdyn_bad_input_" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(dir);
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  for (const char* subcommand : {"derive", "evaluate"}) {
    DYNAMIC_SECTION(subcommand) {
      std::string command = "'" + cli.string() + "' " + subcommand + " '" + bad.string() + "' > '" + out.string() +
                            "' 2> '" + err.string() + "'";
      int status = std::system(command.c_str());
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 2);
      auto slurp = [](const fs::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
      };
      std::string stdout_text = slurp(out), stderr_text = slurp(err);
      INFO("stderr: " << stderr_text);
      CHECK(stdout_text.empty());
      // the mass of link 2 is on line 20 of the file
      CHECK_THAT(stderr_text, Catch::Contains(bad.string() + ":20: links[1].m: mass must not be negative"));
    }
  }
  fs::remove_all(dir);
}
