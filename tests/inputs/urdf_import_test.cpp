// URDF in: the shipped UR5 URDF gives the H of its DH-table YAML; export -> import
// round trips give identical H symbolically; fixed joints merge by the parallel-axis theorem;
// what recoverdyn cannot model is rejected with a DescriptionError.
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/overlay.hpp"
#include "generator/description/urdf_reader.hpp"
#include "generator/description/urdf_writer.hpp"
#include "tests/inputs/inputs_support.hpp"

#include <catch2/catch.hpp>

using namespace recoverdyn;
using namespace recoverdyn::inputs_testing;

namespace {

// export_urdf + import of the pair, in memory (what `export --urdf` then `import --overlay` do).
RobotDescription round_trip(const RobotDescription& robot) {
  UrdfExport exported = export_urdf(robot, "round_trip.urdf");
  Overlay overlay = exported.overlay ? parse_overlay_for(*exported.overlay, "round_trip.overlay.yaml", "round_trip.urdf")
                                     : Overlay{"round_trip.urdf", "round_trip.urdf", {}, YAML::Node()};
  if (!exported.overlay) overlay.root = YAML::Load("{}");
  UrdfImport imported = import_with_overlay(overlay, exported.urdf);
  return parse_robot_description_node(imported.description, "round_trip.overlay.yaml");
}

}  // namespace

TEST_CASE("UR5: the URDF file and the standard-DH YAML give the same inertia matrix", "[inputs][urdf]") {
  RobotDescription from_urdf = read_robot_description(source_path("robots/ur5.urdf"));
  RobotDescription from_yaml = read_robot_description(source_path("robots/ur5.yaml"));
  REQUIRE(from_urdf.joint_count() == 6);
  SymbolicDynamics a = derive_dynamics(from_yaml), b = derive_dynamics(from_urdf);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) CHECK(max_inertia_difference(a, b, random_angles(rng, 6)) < 1e-12);
  // Both are exact descriptions of the same bodies: the agreement is in fact exact.
  CHECK(differing_inertia_entries(a, b) == 0);
}

TEST_CASE("UR5 URDF: the tool flange (a fixed leaf) is the end effector, meshes are noted", "[inputs][urdf]") {
  UrdfImport imported = import_urdf(read_text(source_path("robots/ur5.urdf")), "ur5.urdf");
  RobotDescription robot = parse_robot_description_node(imported.description, "ur5.urdf");
  CHECK(robot.tip[2].value == GiNaC::numeric(823, 10000));
  bool mesh_note = false, merge_note = false;
  for (const auto& n : imported.notes) {
    mesh_note = mesh_note || n.find("visual and collision geometry") != std::string::npos;
    merge_note = merge_note || n.find("fixed joint 'flange_joint'") != std::string::npos;
  }
  CHECK(mesh_note);
  CHECK(merge_note);
  // The emitted YAML text (what `recoverdyn import -o` writes) reads back to the same model.
  RobotDescription reread = parse_robot_description(description_yaml_text(imported, "ur5.urdf"), "ur5_imported.yaml");
  CHECK(differing_inertia_entries(derive_dynamics(robot), derive_dynamics(reread)) == 0);
}

TEST_CASE("export -> import round trip gives an identical symbolic H", "[inputs][urdf][roundtrip]") {
  for (const char* file : {"robots/pd1991_decoupled_axis.yaml", "robots/iiwa7_fixed.yaml"}) {
    INFO(file);
    RobotDescription original = read_robot_description(source_path(file));
    RobotDescription back = round_trip(original);
    CHECK(back.symbol_order.size() == original.symbol_order.size());  // design symbols survive (overlay)
    SymbolicDynamics a = derive_dynamics(original), b = derive_dynamics(back);
    CHECK(differing_inertia_entries(a, b) == 0);
    CHECK(back.gravity.has_value() == original.gravity.has_value());
  }
}

TEST_CASE("export -> import keeps a free-floating base and failed joints", "[inputs][urdf][roundtrip]") {
  RobotDescription original = read_robot_description(source_path("robots/ur5_free_floating.yaml"));
  REQUIRE(original.base.mode == BaseMode::free_floating);
  REQUIRE_FALSE(original.links[2].actuated);
  RobotDescription back = round_trip(original);
  CHECK(back.base.mode == BaseMode::free_floating);
  CHECK_FALSE(back.links[2].actuated);
  SymbolicDynamics a = derive_dynamics(original), b = derive_dynamics(back);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3; ++trial) CHECK(max_inertia_difference(a, b, random_angles(rng, 6)) < 1e-12);
}

TEST_CASE("a fixed joint merges its child into the parent body (parallel-axis theorem)", "[inputs][urdf]") {
  // One revolute joint about z; link1: m = 2 at x = 0.1, izz = 0.02; payload on a fixed joint at
  // x = 0.3, turned a quarter about z: m = 1, izz = 0.01. The inertia about the joint axis is
  // H11 = 0.02 + 2 * 0.1^2 + 0.01 + 1 * 0.3^2 = 0.14, whatever q is.
  const std::string urdf = R"(<robot name="merge">
    <link name="base"/>
    <joint name="q1" type="continuous"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/></joint>
    <link name="link1"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
      <inertia ixx="0.01" iyy="0.015" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="weld" type="fixed"><parent link="link1"/><child link="payload"/><origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/></joint>
    <link name="payload"><inertial><mass value="1"/><inertia ixx="0.004" iyy="0.008" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  </robot>)";
  RobotDescription robot = parse_urdf_description(urdf, "merge.urdf");
  REQUIRE(robot.joint_count() == 1);
  CHECK(robot.links[0].inertial.mass.value == 3);
  CHECK(robot.links[0].inertial.com[0].value == GiNaC::numeric(1, 6));  // (2 * 0.1 + 0.3) / 3
  // The payload's x and y axes are swapped by the quarter turn: ixx of the merged body gets 0.008.
  CHECK(robot.links[0].inertial.inertia[0].value == GiNaC::numeric(18, 1000));
  SymbolicDynamics d = derive_dynamics(robot);
  TrigCanonicalizer canon(d.coordinates);
  CHECK(canon.is_zero(d.inertia(0, 0) - GiNaC::numeric(14, 100)));
}

TEST_CASE("URDF features recoverdyn cannot model are rejected with a reason", "[inputs][urdf]") {
  auto rejects = [](const std::string& urdf, const std::string& why) {
    INFO(urdf);
    try {
      parse_urdf_description(urdf, "bad.urdf");
      FAIL("accepted");
    } catch (const DescriptionError& e) {
      CHECK_THAT(e.what(), Catch::Contains(why));
      CHECK(e.file() == "bad.urdf");
    }
  };
  const std::string link = R"(<inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>)";
  rejects("<robot name='x'><link name='a'/>", "not a valid URDF");
  rejects("not xml at all", "not a valid URDF");
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link +
              "</link><joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>",
          "joint type not supported");
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link + "</link><link name='c'>" + link +
              "</link><joint name='j1' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/><limit effort='1' velocity='1'/></joint>"
              "<joint name='j2' type='revolute'><parent link='a'/><child link='c'/><axis xyz='0 0 1'/><limit effort='1' velocity='1'/>"
              "<mimic joint='j1' multiplier='2' offset='0.5'/></joint></robot>",
          "a mimic joint (q = 2 j1 + 0.5) is not supported as a constraint");
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link +
              "</link><joint name='j' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0.7071 0.7071 0'/></joint></robot>",
          "exact unit vector");
  rejects("<robot name='x'><link name='a'/></robot>", "no revolute, continuous or prismatic joint");
  UrdfImportOptions free_floating;
  free_floating.base_mode = "free-floating";
  CHECK_THROWS_AS(parse_urdf_description("<robot name='x'><link name='a'/><link name='b'>" + link +
                                             "</link><joint name='j' type='continuous'><parent link='a'/><child link='b'/></joint></robot>",
                                         "bad.urdf", free_floating),
                  DescriptionError);  // a moving base needs the base link's inertial
}

TEST_CASE("overlay: errors name the overlay file and line", "[inputs][overlay]") {
  std::string text = "urdf: ur5.urdf\nbase: {mode: free-floating, mass: 100, inertia: [1, 1, 1, 0, 0, 0]}\nfailed_joints: [no_such_joint]\n";
  Overlay overlay = parse_overlay_for(text, "o.yaml", source_path("robots/ur5.urdf"));
  try {
    import_with_overlay(overlay, read_text(source_path("robots/ur5.urdf")));
    FAIL("accepted");
  } catch (const DescriptionError& e) {
    CHECK(e.file() == "o.yaml");
    CHECK(e.line() == 3);
    CHECK_THAT(e.reason(), Catch::Contains("no_such_joint"));
  }
  CHECK_THROWS_AS(parse_overlay_for("urdf: x.urdf\nbogus: 1\n", "o.yaml", "x.urdf"), DescriptionError);
}
