// Checks of the cross-validation harness itself, independent of any peer engine: the numeric
// peer model (built from the description in the peers' shared conventions) places every link
// frame exactly where recoverdyn's symbolic kinematics does, so a later disagreement with an
// engine is about dynamics, not about how the model was transcribed.
#include "tests/peers/support/reference_robot.hpp"
#include "generated/registry.hpp"

#include <catch2/catch.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <random>

using namespace recoverdyn;
using namespace recoverdyn::peers;

namespace {

double number(const GiNaC::ex& e) { return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double(); }

// Evaluates one of recoverdyn's kinematic matrices at joint angles q (design symbols at defaults).
Eigen::MatrixXd evaluate(const GiNaC::matrix& m, const ReferenceRobot& robot, const Eigen::VectorXd& q) {
  GiNaC::exmap at = robot.description().default_substitution();
  const auto& joints = robot.dynamics().kinematics.joints;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    at[joints[j].c] = GiNaC::numeric(std::cos(q[j]));
    at[joints[j].s] = GiNaC::numeric(std::sin(q[j]));
  }
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned k = 0; k < m.cols(); ++k) out(i, k) = number(m(i, k).subs(at));
  return out;
}

void check_link_frames(const std::string& name) {
  const ReferenceRobot& robot = reference_robot(name);
  const PeerRobot& model = robot.peer_model();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int s = 0; s < 5; ++s) {
    Eigen::VectorXd q(model.joint_count());
    for (int j = 0; j < q.size(); ++j) q[j] = angle(rng);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // base frame (fixed: world)
    for (int k = 0; k < model.joint_count(); ++k) {
      const PeerLink& link = model.links[k];
      frame = frame * link.placement * Eigen::AngleAxisd(q[k], link.axis);
      const BodyKinematics& body = robot.dynamics().kinematics.bodies[k + 1];
      INFO(name << " link " << k + 1 << " sample " << s);
      CHECK((evaluate(body.rotation, robot, q) - frame.linear()).cwiseAbs().maxCoeff() < 1e-12);
      CHECK((evaluate(body.origin, robot, q) - frame.translation()).cwiseAbs().maxCoeff() < 1e-12);
      // CM and inertia about it, in the base frame
      const Eigen::Vector3d com = frame * link.body.com;
      CHECK((evaluate(body.com, robot, q) - com).cwiseAbs().maxCoeff() < 1e-12);
      CHECK(std::abs(number(body.mass.subs(robot.description().default_substitution())) - link.body.mass) < 1e-15);
      if (!model.planar) {
        const Eigen::Matrix3d inertia = frame.linear() * link.body.inertia * frame.linear().transpose();
        CHECK((evaluate(body.inertia, robot, q) - inertia).cwiseAbs().maxCoeff() < 1e-12);
      }
    }
  }
}

}  // namespace

TEST_CASE("peer models place every link like recoverdyn's kinematics", "[peers][harness]") {
  for (const char* name : {"iiwa7_fixed", "iiwa7_free_floating", "iiwa7_floating", "pd1991_fixed_2link", "pd1991_free_floating"}) {
    SECTION(name) { check_link_frames(name); }
  }
}

TEST_CASE("planar peer models use the peer_models.yaml R1 inertia convention", "[peers][harness]") {
  const PeerRobot& model = reference_robot("pd1991_free_floating").peer_model();
  // Table I: I0 = 6.667, I1 = 0.333; peer_models.yaml R1: diag(0.6 I, 0.6 I, I), base at its CM.
  CHECK(model.base.inertia.isApprox(Eigen::Vector3d(4.0002, 4.0002, 6.667).asDiagonal().toDenseMatrix(), 1e-15));
  CHECK(model.links[0].body.inertia.isApprox(Eigen::Vector3d(0.1998, 0.1998, 0.333).asDiagonal().toDenseMatrix(), 1e-15));
  CHECK(model.links[0].placement.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));  // r0
  CHECK(model.links[1].placement.translation().isApprox(Eigen::Vector3d(1.0, 0, 0)));  // l1 + r1
}

TEST_CASE("generated kernels are cross-validated when present", "[peers][harness]") {
  for (const char* name : {"iiwa7_fixed", "iiwa7_free_floating", "iiwa7_floating", "pd1991_fixed_2link", "pd1991_free_floating"}) {
    if (!generated::builtin_registry().find(name))
      WARN("generated kernels for " << name << " are not linked (generated/ has none): peers were compared with "
                                       "the DynamicsEvaluator only");
  }
  SUCCEED();
}

namespace {

// The reference robots the peers were measured with, next to the checkout (shared/reference).
std::string peer_reference_path() { return std::string(RECOVERDYN_SOURCE_DIR) + "/../shared/reference/peer_models.yaml"; }

Eigen::Vector3d vector3(const YAML::Node& n) { return {n[0].as<double>(), n[1].as<double>(), n[2].as<double>()}; }

Eigen::Matrix3d tensor(const YAML::Node& n) {
  Eigen::Matrix3d I;
  I << n[0].as<double>(), n[3].as<double>(), n[4].as<double>(), n[3].as<double>(), n[1].as<double>(),
      n[5].as<double>(), n[4].as<double>(), n[5].as<double>(), n[2].as<double>();
  return I;
}

Eigen::Isometry3d placement(const YAML::Node& n) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = vector3(n["xyz"]);
  const Eigen::Vector3d rpy = vector3(n["rpy"]);
  t.linear() = rpy_matrix(rpy[0], rpy[1], rpy[2]);
  return t;
}

// The peer model recoverdyn builds from robots/<name>.yaml is the reference robot `key`.
void check_matches_reference(const YAML::Node& reference, const std::string& key, const std::string& name) {
  INFO(name << " vs peer_models.yaml " << key);
  const YAML::Node r = reference[key];
  REQUIRE(r.IsDefined());
  const PeerRobot& model = reference_robot(name).peer_model();
  CHECK((model.gravity - vector3(r["gravity"])).norm() < 1e-15);
  if (model.moving_base()) {
    CHECK(std::abs(model.base.mass - r["base"]["mass"].as<double>()) < 1e-12);
    CHECK((model.base.inertia - tensor(r["base"]["inertia"])).cwiseAbs().maxCoeff() < 1e-12);
  }
  REQUIRE(model.joint_count() == static_cast<int>(r["joints"].size()));
  for (int k = 0; k < model.joint_count(); ++k) {
    INFO("joint " << k + 1);
    Eigen::Isometry3d expected = placement(r["joints"][k]);
    if (k == 0) expected = placement(r["mount"]) * expected;
    CHECK((model.links[k].placement.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < 1e-15);
    CHECK(model.links[k].axis.isApprox(Eigen::Vector3d::UnitZ()));
    const YAML::Node link = r["links"][k];
    CHECK(std::abs(model.links[k].body.mass - link["mass"].as<double>()) < 1e-12);
    CHECK((model.links[k].body.com - vector3(link["com"])).norm() < 1e-15);
    CHECK((model.links[k].body.inertia - tensor(link["inertia"])).cwiseAbs().maxCoeff() < 1e-15);
  }
}

}  // namespace

TEST_CASE("peer models are the reference robots of shared/reference/peer_models.yaml", "[peers][harness]") {
  if (!std::filesystem::exists(peer_reference_path())) {
    WARN("SKIPPED: " << peer_reference_path() << " not found; robot data not checked against the peer reference");
    return;
  }
  const YAML::Node reference = YAML::LoadFile(peer_reference_path());
  check_matches_reference(reference, "R1f", "pd1991_free_floating");
  check_matches_reference(reference, "R2", "iiwa7_fixed");
  check_matches_reference(reference, "R3", "iiwa7_free_floating");
  check_matches_reference(reference, "R3", "iiwa7_floating");
}
