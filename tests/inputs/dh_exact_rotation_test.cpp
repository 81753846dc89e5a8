// The rotation Rx(alpha) Rz(theta0) of a DH row whose angles are not quarter turns is kept as the
// exact product of the two circle-point rotations (generator/symbolic/circle_point.hpp), not
// rebuilt from rounded rpy angles: exactly orthogonal, short coefficients, and within 2e-12 rad
// of the true rotation, also next to the rpy singularity (pitch near pi/2), where a detour
// through rpy angles loses about 1e-7 rad.
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

using namespace recoverdyn;

namespace {

double to_double(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

Eigen::Matrix3d numeric(const GiNaC::matrix& m) {
  Eigen::Matrix3d r;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) r(i, j) = to_double(m(i, j));
  return r;
}

// The angle of R_a^T R_b: how far apart two rotations are.
double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// Digits of the largest numerator or denominator among the entries.
std::size_t coefficient_digits(const GiNaC::matrix& m) {
  std::size_t digits = 0;
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) {
      const GiNaC::numeric v = GiNaC::ex_to<GiNaC::numeric>(m(i, j));
      for (const GiNaC::numeric& part : {v.numer(), v.denom()}) {
        std::ostringstream s;
        s << GiNaC::abs(part);
        digits = std::max(digits, s.str().size());
      }
    }
  return digits;
}

struct Case {
  const char* alpha_text;
  double alpha;
  const char* theta_text;
  double theta;
};

}  // namespace

TEST_CASE("a DH row's composite rotation Rx(alpha) Rz(theta0) stays exact", "[inputs][dh]") {
  const Case cases[] = {
      {"0.3", 0.3, "1.1", 1.1},
      {"pi/3", M_PI / 3, "-0.7", -0.7},
      {"pi/4", M_PI / 4, "pi/4", M_PI / 4},
      // R20 = sin(alpha) sin(theta) = 1 - 5e-15: pitch 1.4e-7 rad short of pi/2.
      {"1.5707962267948966", 1.5707962267948966, "pi/2", M_PI / 2},
  };
  for (const Case& c : cases) {
    INFO("alpha = " << c.alpha_text << ", theta0 = " << c.theta_text);
    for (const char* convention : {"modified", "standard"}) {
      INFO(convention);
      const bool modified = std::string(convention) == "modified";
      // Modified: joint 1's placement is Rx(alpha1) Rz(theta0_1). Standard: joint 2's is
      // E_1 Rz(theta0_2) = Tz Tx Rx(alpha1) Rz(theta0_2).
      std::string yaml = std::string("robot: dh_exact\ngeometry: spatial\ndh_convention: ") + convention +
                         "\nbase: {mode: fixed}\nlinks:\n";
      const std::string inertial = " mass: 1, com: [0.01, 0.02, 0.03], inertia: [0.1, 0.1, 0.1, 0, 0, 0]}\n";
      if (modified) {
        yaml += std::string("  - {dh: {alpha: ") + c.alpha_text + ", d: 0.1, theta: {joint: q1, offset: " + c.theta_text +
                "}, r: 0.2}," + inertial;
        yaml += "  - {dh: {alpha: 0, d: 0.3, theta: q2, r: 0}," + inertial;
      } else {
        yaml += std::string("  - {dh: {theta: q1, d: 0.2, a: 0.1, alpha: ") + c.alpha_text + "}," + inertial;
        yaml += std::string("  - {dh: {theta: {joint: q2, offset: ") + c.theta_text + "}, d: 0, a: 0.3, alpha: 0}," +
                inertial;
      }
      const RobotDescription robot = parse_robot_description(yaml, "dh_exact.yaml");
      const JointPlacement& p = robot.links.at(modified ? 0 : 1).placement;
      const GiNaC::matrix R = placement_rotation(p);
      // Exactly orthogonal, with short coefficients, and next to the true rotation.
      const GiNaC::matrix gram = R.transpose().mul(R);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) CHECK(GiNaC::normal(gram(i, j) - (i == j ? 1 : 0)).is_zero());
      CHECK(coefficient_digits(R) <= 40);
      const Eigen::Matrix3d expected = (Eigen::AngleAxisd(c.alpha, Eigen::Vector3d::UnitX()) *
                                        Eigen::AngleAxisd(c.theta, Eigen::Vector3d::UnitZ()))
                                           .toRotationMatrix();
      CHECK(rotation_distance(numeric(R), expected) <= 2e-12);
    }
  }
}
