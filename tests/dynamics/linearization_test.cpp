// `recoverdyn linearize` (generator/cli/linearization.hpp) on paper 1 Fig. 2's robot with the
// first joint failed (free-swinging, no input). At rest in zero gravity A = [0, 1; 0, 0]: the
// linearization sees the passive joint only through B's first row, qdd1 = -h12 / det(H) tau2,
// which vanishes where h12 = 1 + 1.5 cos q2 does (q2 = +-131.81 deg), and its Kalman rank is 2
// whatever q2 (the second-order coupling of eq. (8) that makes the nonlinear system recoverable
// is invisible to a linearization at rest). Moving (qd != 0), the velocity terms couple the
// joints at first order and the linearization is controllable (rank 4).
#include "generator/cli/linearization.hpp"
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace recoverdyn;

namespace {

const RobotDescription& fig2_robot() {
  static const RobotDescription robot =
      read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/pd1991_fixed_2link.yaml");
  return robot;
}

}  // namespace

TEST_CASE("linearize: Fig. 2 at rest with q1 failed", "[linearize]") {
  const DynamicsDerivatives derivatives(fig2_robot());
  const double singular = std::acos(-1.0 / 1.5);  // h12 = 0: 131.81 deg
  const std::vector<std::size_t> q2_only{1};
  double previous = INFINITY;
  for (double distance : {1.0, 0.3, 0.1, 0.01, 1e-4, 0.0}) {
    const double q2 = singular - distance;
    INFO("q2 = " << q2);
    const Linearization lin = linearize(derivatives, {0.4, q2}, {0, 0}, {0, 0}, q2_only);
    Eigen::MatrixXd rest = Eigen::MatrixXd::Zero(4, 4);
    rest.topRightCorner(2, 2).setIdentity();
    CHECK((lin.A - rest).cwiseAbs().maxCoeff() == 0.0);
    for (const auto& e : lin.eigenvalues) CHECK(std::hypot(e[0], e[1]) == 0.0);
    CHECK(lin.rank == 2);
    // The two nonzero singular values are |b|, b = H^-1 e2 (the Kalman matrix is [0 b; b 0]).
    const double b = lin.B.col(0).norm();
    CHECK(std::abs(lin.controllability_singular_values[0] - b) <= 1e-12 * b);
    CHECK(std::abs(lin.controllability_singular_values[1] - b) <= 1e-12 * b);
    // The passive joint's row of B: -h12 / det(H), proportional to h12, zero at h12 = 0.
    const double h12 = 1 + 1.5 * std::cos(q2), passive = std::abs(lin.B(2, 0));
    CHECK(passive < previous);
    CHECK(passive <= 2 * std::abs(h12) + 1e-15);
    previous = passive;
  }
  CHECK(previous <= 1e-15);
}

TEST_CASE("linearize: Fig. 2 fully actuated at rest, and moving with q1 failed", "[linearize]") {
  const DynamicsDerivatives derivatives(fig2_robot());
  const Linearization actuated = linearize(derivatives, {0.4, 1.0}, {0, 0}, {0, 0}, {0, 1});
  CHECK(actuated.rank == 4);
  for (double q2 : {0.5, 1.0, 2.0, 2.3}) {
    const Linearization moving = linearize(derivatives, {0.4, q2}, {0.1, 0.0}, {0, 0}, {1});
    INFO("q2 = " << q2);
    CHECK(moving.rank == 4);
    CHECK(moving.controllability_singular_values.back() > 1e3 * moving.rank_tolerance);
    // The lower blocks are the forward-dynamics partials.
    const ForwardDynamicsDerivatives fd = derivatives.forward({0.4, q2}, {0.1, 0.0}, {0, 0});
    CHECK(moving.A(3, 1) == fd.dqdd_dq[1][1]);
    CHECK(moving.A(2, 3) == fd.dqdd_dqd[0][1]);
    CHECK(moving.B(3, 0) == fd.dqdd_dtau[1][1]);
  }
}
