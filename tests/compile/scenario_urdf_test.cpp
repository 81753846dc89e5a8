// A scenario whose `robot:` is a bare URDF (docs/scenario_format.md, "The robot"): the URDF is
// read with a fixed base at its root link and no gravity, its kernels are compiled at run time,
// and the run follows the physics; an error in the URDF is reported at the URDF's file and line.
#include <catch2/catch.hpp>

#include "tests/compile/cli_run.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {
using namespace recoverdyn::test;

// Two links turning about parallel z axes, 0.4 m apart (written by the test; no robot of the
// project has this name).
const char* two_link_urdf = R"(<?xml version="1.0"?>
<robot name="test_urdf_two_link">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="fore">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.005" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/> <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/> <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/> <child link="fore"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/> <axis xyz="0 0 1"/>
  </joint>
</robot>
)";

// No torque and no gravity: a start at rest stays at rest.
const char* at_rest_scenario = R"(scenario: test_urdf_at_rest
robot: arm.urdf
controller: {law: none}
initial: {shoulder_deg: 20, elbow_deg: 30}
duration: 0.5
output_period: 0.1
)";

}  // namespace

TEST_CASE("a scenario naming a bare URDF simulates it on a fixed base", "[compile][urdf]") {
  Scratch s;
  write_file(s.dir / "arm.urdf", two_link_urdf);
  write_file(s.dir / "rest.yaml", at_rest_scenario);
  const fs::path cache = s.dir / "cache";
  const fs::path csv = s.dir / "rest.csv";
  Run r = run(cache, "simulate '" + (s.dir / "rest.yaml").string() + "' -o '" + csv.string() + "'");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.err.find("generating kernels for test_urdf_two_link") != std::string::npos);
  std::istringstream lines(read_file(csv));
  std::string line;
  std::getline(lines, line);
  // The URDF's joint names are the coordinates; with no gravity and no torque, at rest it stays.
  REQUIRE(line.rfind("t,shoulder,elbow,", 0) == 0);
  int rows = 0;
  while (std::getline(lines, line)) {
    std::vector<double> v;
    for (std::istringstream row(line); std::getline(row, line, ',');) v.push_back(std::stod(line));
    INFO("row at t = " << v.at(0));
    CHECK(v.at(1) == Approx(20.0 * M_PI / 180.0).margin(1e-12));
    CHECK(v.at(2) == Approx(30.0 * M_PI / 180.0).margin(1e-12));
    ++rows;
  }
  CHECK(rows == 6);
}

TEST_CASE("an error in a scenario's bare URDF names the URDF's file and line (exit 2)", "[compile][urdf]") {
  Scratch s;
  std::string bad = two_link_urdf;
  bad.replace(bad.find("<mass value=\"1\"/>"), 17, "<mass value=\"abc\"/>");
  write_file(s.dir / "arm.urdf", bad);
  write_file(s.dir / "rest.yaml", at_rest_scenario);
  Run r = run(s.dir / "cache", "simulate '" + (s.dir / "rest.yaml").string() + "' -o '" + (s.dir / "x.csv").string() + "'");
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find("arm.urdf:") != std::string::npos);
  CHECK(r.err.find("fore") != std::string::npos);
  CHECK(r.err.find("internal error") == std::string::npos);
  CHECK_FALSE(fs::exists(s.dir / "x.csv"));
  // A URDF that is not there is the scenario's error, at its `robot:` line.
  std::string missing_scenario = at_rest_scenario;
  missing_scenario.replace(missing_scenario.find("arm.urdf"), 8, "none.urdf");
  write_file(s.dir / "missing.yaml", missing_scenario);
  Run missing = run(s.dir / "cache", "simulate '" + (s.dir / "missing.yaml").string() + "'");
  INFO(missing.err);
  CHECK(missing.status == 2);
  CHECK(missing.err.find("missing.yaml:2: robot:") != std::string::npos);
}
