// `recoverdyn linearize SCENARIO --at T`: the scenario simulated to t = T (as `simulate` runs it),
// then linearized there:
//   open loop    A, B of x = (q, qd), xdot = (qd, FD(q, qd, tau)) at the applied torque, the
//                failed joints' inputs removed (linearization.hpp: eigenvalues, Kalman test);
//   closed loop  A_cl of the scenario's controller over x_cl = (q, qd, z), z its own states:
//                  d qdd/dx_cl = dFD/d(q, qd) + H^-1 S dtau/dx_cl,  d zdot/dx_cl from the law,
//                S zeroing the failed joints' torques; the law's partials are
//                Controller::jacobian (exact for PD, motor PID and attitude PID, central
//                differences of the law for eqs. 12 and 45), the robot's are exact;
//   and, for a scenario with failed joints, `analyze`'s exact structural verdict of that failure
//   (generator/analysis), beside the margin the linearization shows at this state.
#pragma once

#include "generator/analysis/verdict.hpp"
#include "generator/cli/linearization.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace recoverdyn {

struct StructuralVerdict {
  std::vector<std::string> failed;
  std::string verdict, reason, coupling_method, ignorability_method;
  std::vector<std::string> equations;
};

struct ScenarioLinearization {
  std::string scenario, robot, controller;
  double at = 0;
  std::vector<std::string> coordinates, failed, inputs;
  std::vector<double> q, qd, z, tau;
  Linearization open_loop;
  std::vector<std::string> closed_loop_state;       // q names, <q>_dot, controller_state<k>
  Eigen::MatrixXd A_cl;
  std::vector<std::vector<double>> closed_loop_eigenvalues;  // (re, im), ascending
  bool exact_control_jacobian = false;
  std::optional<StructuralVerdict> structural_verdict;
};

// Throws an InputError for a scenario that cannot be read or a T outside [0, duration] (at the
// scenario's `duration:` line), std::runtime_error when the run stops before T.
ScenarioLinearization linearize_scenario(const std::string& scenario_file, double at,
                                         const std::function<void(const std::string&)>& progress);

}  // namespace recoverdyn
