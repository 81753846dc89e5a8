// `recoverdyn linearize SCENARIO --at T` (generator/cli/scenario_linearization.hpp) on paper 1
// Fig. 2 with joint 1 failed under the recovery law (12), Kp = Kd = 4: the law makes
// z = q1 obey q1dd = Kp (q1_des - q1) - Kd q1d exactly (eqs. 10-12), so in the closed loop the
// q1 rows depend on (q1, q1d) alone with -Kp and -Kd, and A_cl has the designed double pole
// s^2 + 4 s + 4 = (s + 2)^2 beside the zero dynamics of the sacrificed joint q2.
#include "generator/cli/scenario_linearization.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace recoverdyn;

TEST_CASE("linearize scenario: law (12) on Fig. 2 has the designed closed-loop poles", "[linearize][scenario]") {
  const std::string file = std::string(RECOVERDYN_SOURCE_DIR) + "/robots/scenarios/pd1991_fig2_recovery.yaml";
  for (double at : {0.0, 1.5}) {
    INFO("at = " << at);
    const ScenarioLinearization r = linearize_scenario(file, at, {});
    REQUIRE(r.A_cl.rows() == 4);
    CHECK(r.failed == std::vector<std::string>{"q1"});
    CHECK(r.inputs == std::vector<std::string>{"q2"});
    CHECK(r.tau[0] == 0.0);
    // q1's acceleration row: [-Kp, 0, -Kd, 0] (the law is differenced: step-size accuracy).
    CHECK(std::abs(r.A_cl(2, 0) + 4.0) < 1e-7);
    CHECK(std::abs(r.A_cl(2, 2) + 4.0) < 1e-7);
    CHECK(std::abs(r.A_cl(2, 1)) < 1e-7);
    CHECK(std::abs(r.A_cl(2, 3)) < 1e-7);
    // The double pole at -2 (a Jordan block: perturbations of 1e-9 split it by ~sqrt(1e-9)).
    int at_minus_two = 0;
    for (const auto& e : r.closed_loop_eigenvalues) at_minus_two += std::hypot(e[0] + 2.0, e[1]) < 1e-4 ? 1 : 0;
    CHECK(at_minus_two == 2);
    REQUIRE(r.structural_verdict);
    CHECK(r.structural_verdict->verdict == "recoverable_stable");
    CHECK(r.structural_verdict->coupling_method == "canonical form");
  }
  // The run moves q1 towards its set point (20 deg).
  const ScenarioLinearization later = linearize_scenario(file, 1.5, {});
  CHECK(later.q[0] > 0.05);
}
