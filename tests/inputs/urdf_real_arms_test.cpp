// Real public arm URDFs (tests/data/urdf/README.md) load and evaluate; every class of malformed
// inertial, on a moving link and on a link merged through a fixed joint, is exit 2 naming the
// URDF file and the link's line; angles that are not multiples of pi/2 give rotations with
// small exact coefficients.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/exact_text.hpp"
#include "generator/description/urdf_reader.hpp"
#include "generator/symbolic/circle_point.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <sys/wait.h>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;
namespace fs = std::filesystem;

namespace {

int run_cli(const std::string& arguments, const std::string& log) {
  std::string command = std::string(RECOVERDYN_BINARY_DIR) + "/recoverdyn " + arguments + " > " + log + " 2>&1";
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("recoverdyn_urdf_arms_" + name);
  fs::create_directories(dir);
  return dir;
}

std::string zeros(std::size_t n, const char* value) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? "," : "") + std::string(value);
  return s;
}

}  // namespace

TEST_CASE("real arm URDFs load and evaluate (recoverdyn evaluate, exit 0)", "[inputs][urdf][arms]") {
  struct Arm {
    const char* file;
    std::size_t joints;
  };
  for (const Arm& arm : {Arm{"panda.urdf", 8}, Arm{"kinova_gen3.urdf", 7}, Arm{"unitree_z1.urdf", 7},
                         Arm{"talos_left_arm.urdf", 6}}) {
    INFO(arm.file);
    std::string path = source_path(std::string("tests/data/urdf/") + arm.file);
    RobotDescription robot = read_robot_description(path);
    CHECK(robot.joint_count() == arm.joints);
    fs::path log = scratch("evaluate") / (std::string(arm.file) + ".log");
    CHECK(run_cli("evaluate " + path + " --q " + zeros(arm.joints, "0.3") + " --qd " + zeros(arm.joints, "0.2"),
                  log.string()) == 0);
    INFO(read_text(log.string()));
  }
}

TEST_CASE("free-floating robots with general joint-origin angles evaluate", "[inputs][urdf][arms]") {
  for (const char* file : {"tests/peers/data/iiwa7_free_floating_general_angles.yaml",
                           "tests/peers/data/kinova_gen3_free_floating.yaml",
                           "tests/peers/data/panda_free_floating.yaml"}) {
    INFO(file);
    RobotDescription robot = read_robot_description(source_path(file));
    fs::path log = scratch("evaluate_ff") / (fs::path(file).filename().string() + ".log");
    int status = run_cli("evaluate " + source_path(file) + " --q " + zeros(robot.joint_count(), "0.4") + " --qd " +
                             zeros(robot.joint_count(), "0.1"),
                         log.string());
    INFO(read_text(log.string()));
    CHECK(status == 0);
  }
}

TEST_CASE("a malformed inertial anywhere in a URDF is exit 2 with the URDF's file and line", "[inputs][urdf][malformed]") {
  // The link whose inertial is malformed starts at line 12 (link1, moving) or 20 (tool, merged
  // through the fixed joint 'weld').
  for (const char* kind : {"empty_mass", "mass_not_a_number", "missing_ixx"}) {
    for (const char* where : {"moving", "merged"}) {
      std::string name = std::string(kind) + "_on_" + where + "_link.urdf";
      INFO(name);
      std::string path = source_path("tests/data/urdf/malformed/" + name);
      bool moving = std::string(where) == "moving";
      try {
        read_robot_description(path);
        FAIL("accepted");
      } catch (const DescriptionError& e) {
        CHECK(e.file() == path);
        CHECK(e.line() == (moving ? 12 : 20));
        CHECK_THAT(e.field(), Catch::Contains(moving ? "link 'link1'" : "link 'tool'"));
        CHECK_THAT(e.field(), Catch::Contains("inertial"));
      }
      fs::path log = scratch("malformed") / (name + ".log");
      CHECK(run_cli("evaluate " + path + " --q 0.1 --qd 0", log.string()) == 2);
      std::string text = read_text(log.string());
      CHECK_THAT(text, Catch::Contains(name + ":" + (moving ? "12" : "20") + ":"));
      CHECK_THAT(text, !Catch::Contains("internal error"));
    }
  }
}

TEST_CASE("general angles become rational circle points with small coefficients", "[inputs][urdf][angles]") {
  for (double angle : {0.3, 0.5, 0.6, 0.649, -0.7853981633974483, 3.1416, 3.14159, 1.5708, 2.7629e-18, 1e-7}) {
    INFO(angle);
    auto [c, s] = circle_point(*exact_decimal_of_double(angle));
    GiNaC::numeric cn = GiNaC::ex_to<GiNaC::numeric>(c), sn = GiNaC::ex_to<GiNaC::numeric>(s);
    CHECK((cn * cn + sn * sn - 1).is_zero());  // exactly on the circle
    CHECK(std::abs(std::remainder(std::atan2(sn.to_double(), cn.to_double()) - angle, 2 * M_PI)) <= circle_point_angle_error);
    // coefficients stay short: the common denominator has at most 26 digits
    std::ostringstream text;
    text << cn.denom();
    CHECK(text.str().size() <= 26);
  }
  // quarter turns stay exact
  auto [c, s] = circle_point(GiNaC::Pi / 2);
  CHECK(c.is_zero());
  CHECK(s == 1);
}

TEST_CASE("numeric evaluation survives intermediate values beyond the double range", "[inputs][urdf][angles]") {
  // Exact products of rational rotations keep their integer content inside sums and the
  // reciprocal outside (GiNaC's normal form), so a long chain at general angles has slots of
  // 1e400 and 1e-400 whose product is modest: the root cause of "non-finite inertia matrix".
  GiNaC::symbol x("x"), y("y");
  GiNaC::numeric big = GiNaC::numeric(10).power(400);
  GiNaC::numeric q = 10 * big + 7, c1 = (3 * big + 1) / q, c2 = (7 * big + 2) / q;  // ~0.3, ~0.7
  GiNaC::ex e = (c1 * x + c2 * y) * (x + 1);  // stored as (1/q) * ((3 big + 1) x + (7 big + 2) y) * (x + 1)
  ExpressionTape tape({x, y}, {e});
  std::vector<double> v = tape.evaluate({0.5, 2.0});
  REQUIRE(std::isfinite(v[0]));
  double expected = (c1.to_double() * 0.5 + c2.to_double() * 2.0) * 1.5;
  CHECK(v[0] == Approx(expected).epsilon(1e-15));
}
