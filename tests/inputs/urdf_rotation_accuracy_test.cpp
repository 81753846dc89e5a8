// A URDF origin's rotation next to the rpy singularity (pitch near +-pi/2, common in CAD
// exports: "1.5708") keeps the documented bound: the model's rotation is within a few 1e-12 rad
// of the file's (three circle points of 1e-12 each), not snapped to the singular pitch.
#include "generator/description/robot_description.hpp"
#include "generator/description/urdf_reader.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <string>

using namespace recoverdyn;

namespace {

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d numeric(const GiNaC::matrix& m) {
  Eigen::Matrix3d r;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) r(i, j) = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(m(i, j))).to_double();
  return r;
}

std::string link(const std::string& name) {
  return "  <link name=\"" + name +
         "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
         "</inertial></link>\n";
}

}  // namespace

TEST_CASE("URDF origins next to pitch = pi/2 keep their rotation within 3e-12 rad", "[inputs][urdf][angles]") {
  struct Origin {
    const char* text;
    double roll, pitch, yaw;
  };
  // 8.5e-13 rad, 1.3e-6 rad and 3.7e-6 rad short of pi/2, and one just beyond -pi/2.
  const Origin origins[] = {{"0.2 1.5707963267940 0.4", 0.2, 1.5707963267940, 0.4},
                            {"0.2 1.570795 0.4", 0.2, 1.570795, 0.4},
                            {"0.1 1.5708 -0.3", 0.1, 1.5708, -0.3},
                            {"-0.5 -1.5707 0.7", -0.5, -1.5707, 0.7}};
  std::string urdf = "<robot name=\"near_gimbal\">\n  <link name=\"base\"/>\n";
  std::string parent = "base";
  int k = 0;
  for (const Origin& o : origins) {
    const std::string child = "l" + std::to_string(++k);
    urdf += link(child);
    urdf += "  <joint name=\"j" + std::to_string(k) + "\" type=\"revolute\"><parent link=\"" + parent +
            "\"/><child link=\"" + child + "\"/><origin xyz=\"0 0 0.1\" rpy=\"" + o.text +
            "\"/><axis xyz=\"0 0 1\"/><limit effort=\"1\" velocity=\"1\" lower=\"-3\" upper=\"3\"/></joint>\n";
    parent = child;
  }
  urdf += "</robot>\n";
  const RobotDescription robot = parse_urdf_description(urdf, "near_gimbal.urdf");
  REQUIRE(robot.links.size() == std::size(origins));
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Origin& o = origins[i];
    INFO("rpy = " << o.text);
    const Eigen::Matrix3d model = numeric(placement_rotation(robot.links[i].placement));
    const double distance = Eigen::AngleAxisd(model.transpose() * rpy(o.roll, o.pitch, o.yaw)).angle();
    INFO("distance " << distance);
    CHECK(distance <= 3e-12);
  }
}
