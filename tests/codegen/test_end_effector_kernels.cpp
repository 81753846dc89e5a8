// Named end effectors of a kinematic tree through the catalogue, the emitted kernels and the
// runtime: the committed dual-arm spacecraft's table carries the parent array and the names,
// its end_effectors / end_effectors_jacobian kernels agree with the kinematic model the
// generator derived them from (evaluated here straight from the symbolic expressions) and with
// differences of the positions, the generalized Jacobians with the runtime's own differences of
// the momentum map, and the first named end effector is the single end_effector. A serial robot
// keeps E = 0, a serial parent array and no new kernels.
#include "generated/registry.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/model/kinematic_model.hpp"
#include "runtime/model/robot_model.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace recoverdyn;
using runtime::Matrix;
using runtime::Vector;
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

namespace {

const runtime::KernelTable& builtin(const std::string& name) {
  const runtime::KernelTable* table = generated::builtin_registry().find(name);
  REQUIRE(table != nullptr);
  return *table;
}

// The kinematic model's expression at q and the description's default parameters.
struct SymbolicPoint {
  const RobotDescription robot;
  const KinematicModel kin;
  explicit SymbolicPoint(const std::string& file)
      : robot(read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + file)),
        kin(build_kinematics(robot)) {}
  double at(const GiNaC::ex& e, const Vector& q) const {
    GiNaC::exmap m = robot.default_substitution();
    const auto coordinates = kin.coordinates();
    for (std::size_t k = 0; k < coordinates.size(); ++k) {
      const Coordinate& c = coordinates[k];
      m[c.q] = q[static_cast<Eigen::Index>(k)];
      m[c.c] = std::cos(q[static_cast<Eigen::Index>(k)]);
      m[c.s] = std::sin(q[static_cast<Eigen::Index>(k)]);
    }
    return GiNaC::ex_to<GiNaC::numeric>(e.subs(m).evalf()).to_double();
  }
};

Vector sample_q(int n, double phase) {
  Vector q(n);
  for (int k = 0; k < n; ++k) q[k] = 0.9 * std::sin(1.3 * k + phase) + 0.2;
  return q;
}

}  // namespace

TEST_CASE("a tree's table carries its parent array and named end effectors", "[codegen][end_effectors]") {
  runtime::RobotModel model(builtin("dual_arm_free_floating"));
  CHECK(model.link_parents() == std::vector<int>{-1, 0, 1, -1, 3, 4});
  CHECK(model.end_effector_names() == std::vector<std::string>{"arm_a", "arm_b"});
  CHECK(model.end_effector_links() == std::vector<int>{2, 5});
  REQUIRE(model.table().end_effectors_generalized_jacobian != nullptr);

  // A serial chain: E = 0, lambda(k) = k - 1, none of the new kernels.
  runtime::RobotModel serial(builtin("pd1991_free_floating"));
  CHECK(serial.link_parents() == std::vector<int>{-1, 0});
  CHECK(serial.end_effector_count() == 0);
  CHECK(serial.table().end_effectors == nullptr);
  CHECK(serial.table().end_effectors_jacobian == nullptr);
  CHECK(serial.table().end_effectors_generalized_jacobian == nullptr);
  CHECK(serial.end_effectors(Vector::Zero(2)).rows() == 0);
}

TEST_CASE("named end-effector kernels agree with the kinematic model of the tree", "[codegen][end_effectors]") {
  const SymbolicPoint symbolic("dual_arm_free_floating.yaml");
  runtime::RobotModel model(builtin("dual_arm_free_floating"));
  const int n = model.dof(), E = model.end_effector_count();
  REQUIRE(E == 2);
  for (double phase : {0.0, 1.1, 2.7}) {
    const Vector q = sample_q(n, phase);
    const auto x = model.end_effectors(q);
    const Matrix J = model.end_effectors_jacobian(q);
    double position_error = 0, jacobian_error = 0, difference_error = 0;
    for (int e = 0; e < E; ++e) {
      const KinematicModel::Point& point = symbolic.kin.end_effectors[static_cast<std::size_t>(e)];
      for (int i = 0; i < 3; ++i) {
        position_error = std::max(position_error, std::abs(x(e, i) - symbolic.at(point.position(i, 0), q)));
        for (int j = 0; j < n; ++j)
          jacobian_error = std::max(jacobian_error, std::abs(J(3 * e + i, j) - symbolic.at(point.jacobian(i, j), q)));
      }
    }
    // dx/dq by central differences of the position kernel (truncation ~h^2, round-off ~eps/h).
    for (int j = 0; j < n; ++j) {
      const double h = 1e-5;
      Vector plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const Points d = (model.end_effectors(plus) - model.end_effectors(minus)) / (2 * h);
      for (int e = 0; e < E; ++e)
        for (int i = 0; i < 3; ++i) difference_error = std::max(difference_error, std::abs(J(3 * e + i, j) - d(e, i)));
    }
    INFO("phase " << phase << ": position " << position_error << ", jacobian " << jacobian_error << ", differences "
                  << difference_error);
    CHECK(position_error <= 1e-12);
    CHECK(jacobian_error <= 1e-12);
    CHECK(difference_error <= 1e-8);
    // Branches: arm A's joints (0-2) do not move arm B's point (rows 3-5) and vice versa.
    CHECK(J.block(0, 3, 3, 3).cwiseAbs().maxCoeff() == 0.0);
    CHECK(J.block(3, 0, 3, 3).cwiseAbs().maxCoeff() == 0.0);
    // The first named end effector is the single one.
    CHECK((x.row(0).transpose() - model.end_effector(q)).norm() <= 1e-14);
    CHECK((J.topRows(3) - [&] {
             Matrix J1(3, n);
             model.table().end_effector_jacobian(q.data(), J1.data(), nullptr);
             return J1;
           }()).cwiseAbs().maxCoeff() <= 1e-14);
  }
}

TEST_CASE("named generalized Jacobians agree with the momentum map's differences", "[codegen][end_effectors]") {
  for (const std::string robot : {"dual_arm_free_floating", "dual_arm_spatial_free_floating"}) {
    INFO(robot);
    const runtime::KernelTable& table = builtin(robot);
    runtime::KernelTable without = table;  // the runtime's fallback: differences of R0 (p_e + r)
    without.end_effectors_generalized_jacobian = nullptr;
    runtime::RobotModel model(table), differenced(without);
    const int n = model.dof();
    REQUIRE(model.end_effector_count() == 2);
    const Vector q = sample_q(n, 0.4);
    const Matrix J = model.end_effectors_generalized_jacobian(q);
    const Matrix D = differenced.end_effectors_generalized_jacobian(q);
    INFO("kernel vs differences: " << (J - D).cwiseAbs().maxCoeff());
    CHECK((J - D).cwiseAbs().maxCoeff() <= 1e-7 * (1 + J.cwiseAbs().maxCoeff()));
    // The first block is the primary end effector's J*; cross-arm blocks are not zero on a
    // free-floating base (the spacecraft's reaction moves every point).
    CHECK((J.topRows(3) - model.generalized_jacobian(q)).cwiseAbs().maxCoeff() <= 1e-12);
    const int half = n / 2;
    CHECK(J.block(3, 0, 3, half).cwiseAbs().maxCoeff() > 1e-3);
    // Spatial: the stacked linear Jacobians agree with differences of the positions too.
    const Matrix Jb = model.end_effectors_jacobian(q);
    double difference_error = 0;
    for (int j = 0; j < n; ++j) {
      Vector plus = q, minus = q;
      plus[j] += 1e-5;
      minus[j] -= 1e-5;
      const Points d = (model.end_effectors(plus) - model.end_effectors(minus)) / 2e-5;
      for (int e = 0; e < 2; ++e)
        for (int i = 0; i < 3; ++i) difference_error = std::max(difference_error, std::abs(Jb(3 * e + i, j) - d(e, i)));
    }
    CHECK(difference_error <= 1e-8);
  }
}
