#include "generator/cli/scenario_linearization.hpp"

#include "generated/registry.hpp"
#include "generator/analysis/failure_analysis.hpp"
#include "generator/cli/cli_common.hpp"
#include "generator/compile/robot_cache.hpp"
#include "generator/description/description_reader.hpp"
#include "runtime/scenario/scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <stdexcept>

namespace recoverdyn {

namespace {

// `--at` against the scenario's duration, reported at its `duration:` line.
void check_time(const runtime::Scenario& scenario, double at) {
  const double end = scenario.setup.duration;
  if (at >= 0 && at <= end) return;
  int line = 0;
  try {
    const YAML::Node root = YAML::LoadFile(scenario.file);
    if (root["duration"]) line = root["duration"].Mark().line + 1;
  } catch (const YAML::Exception&) {
  }
  const std::string reason = at < 0 ? fmt::format("--at {:.6g} is negative (a time in [0, {:.6g}] s)", at, end)
                                    : fmt::format("--at {:.6g} is beyond the scenario's end ({:.6g} s)", at, end);
  throw runtime::ScenarioError(scenario.file, line, "duration", reason);
}

std::vector<std::vector<double>> sorted_eigenvalues(const Eigen::MatrixXd& A) {
  std::vector<std::vector<double>> out;
  if (A.size() == 0) return out;
  const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  for (Eigen::Index i = 0; i < lambda.size(); ++i) out.push_back({lambda(i).real(), lambda(i).imag()});
  std::sort(out.begin(), out.end());
  return out;
}

// The scenario's design parameters on the symbolic model, as on the kernels.
RobotDescription scenario_robot(const runtime::Scenario& scenario) {
  RobotDescription robot = read_robot_description(scenario.robot_file);
  std::map<std::string, GiNaC::ex> values;
  for (const auto& [name, value] : scenario.parameters) values[name] = GiNaC::numeric(value);
  cli::apply_overrides(robot, values);
  return robot;
}

StructuralVerdict structural_verdict(const RobotDescription& robot, const std::vector<std::string>& failed) {
  const analysis::AnalysisReport report = analysis::analyze_failures(robot, {failed});
  const analysis::FailureAnalysis& f = report.failures.at(0);
  StructuralVerdict v;
  v.failed = failed;
  v.verdict = analysis::to_string(f.verdict);
  v.reason = f.verdict_reason;
  v.coupling_method = f.coupling_method;
  v.ignorability_method = f.ignorability_method;
  v.equations = f.equations;
  return v;
}

}  // namespace

ScenarioLinearization linearize_scenario(const std::string& scenario_file, double at,
                                         const std::function<void(const std::string&)>& progress) {
  compile::RobotCache cache;
  auto lookup = [&](const runtime::RobotReference& robot) -> const runtime::KernelTable* {
    if (!robot.name.empty())
      if (const runtime::KernelTable* builtin = generated::builtin_registry().find(robot.name)) return builtin;
    return &cache.load(robot.file, progress);
  };
  runtime::Scenario scenario = runtime::load_scenario(scenario_file, lookup);
  check_time(scenario, at);
  runtime::RobotModel model(*scenario.kernels);
  runtime::apply_parameters(scenario, model);
  const std::unique_ptr<runtime::Controller> controller = runtime::make_controller(scenario, model);
  runtime::SimulationSetup setup = scenario.setup;
  runtime::OdeState x;
  if (at > 0) {
    setup.duration = at;
    const runtime::Simulator simulator(model, *controller, setup);
    const runtime::SimulationResult run = simulator.run();
    if (!run.completed) throw std::runtime_error("the scenario stops before --at: " + run.stop_reason);
    x = run.final_state;
  }
  const runtime::Simulator simulator(model, *controller, scenario.setup);
  if (at == 0) x = simulator.initial_state();

  const int n = model.dof();
  const runtime::Vector q = Eigen::Map<const runtime::Vector>(x.data(), n);
  const runtime::Vector qd = Eigen::Map<const runtime::Vector>(x.data() + n, n);
  const runtime::Vector z = simulator.controller_state(x);
  runtime::Vector tau;
  const runtime::ControlResult status = simulator.applied_torque(at, q, qd, z, tau);
  if (!status.ok) throw std::runtime_error("the controller cannot be evaluated at --at: " + status.message);

  const RobotDescription robot = scenario_robot(scenario);
  const DynamicsDerivatives derivatives(robot);
  ScenarioLinearization r;
  r.scenario = scenario.name;
  r.robot = scenario.robot_name;
  r.controller = controller->description();
  r.at = at;
  for (const auto& c : derivatives.coordinates()) r.coordinates.push_back(c.name);
  if (r.coordinates != model.coordinate_names())
    throw std::runtime_error("the symbolic model's coordinates differ from the kernels' ones");
  r.failed = scenario.failed_joints;
  r.q.assign(q.data(), q.data() + n);
  r.qd.assign(qd.data(), qd.data() + n);
  r.z.assign(z.data(), z.data() + z.size());
  r.tau.assign(tau.data(), tau.data() + n);
  std::vector<std::size_t> inputs;
  const auto& coordinates = derivatives.coordinates();
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (coordinates[i].actuated && std::find(r.failed.begin(), r.failed.end(), coordinates[i].name) == r.failed.end()) {
      inputs.push_back(i);
      r.inputs.push_back(coordinates[i].name);
    }
  r.open_loop = linearize(derivatives, r.q, r.qd, r.tau, inputs);

  // Closed loop over (q, qd, z).
  runtime::ControlJacobian K;
  const runtime::ControlResult jacobian_status = controller->jacobian(at, q, qd, z, K);
  if (!jacobian_status.ok) throw std::runtime_error("the controller's Jacobian fails at --at: " + jacobian_status.message);
  r.exact_control_jacobian = controller->exact_jacobian();
  for (int i : scenario.setup.failed_joints) {  // S: a failed joint's torque is 0 whatever the law
    K.dtau_dq.row(i).setZero();
    K.dtau_dqd.row(i).setZero();
    K.dtau_dz.row(i).setZero();
  }
  const ForwardDynamicsDerivatives fd = derivatives.forward(r.q, r.qd, r.tau);
  Eigen::MatrixXd Hinv(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) Hinv(i, j) = fd.dqdd_dtau[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const auto m = z.size();
  r.A_cl = Eigen::MatrixXd::Zero(2 * n + m, 2 * n + m);
  r.A_cl.topLeftCorner(2 * n, 2 * n) = r.open_loop.A;
  r.A_cl.block(n, 0, n, n) += Hinv * K.dtau_dq;
  r.A_cl.block(n, n, n, n) += Hinv * K.dtau_dqd;
  r.A_cl.block(n, 2 * n, n, m) = Hinv * K.dtau_dz;
  r.A_cl.block(2 * n, 0, m, n) = K.dzdot_dq;
  r.A_cl.block(2 * n, n, m, n) = K.dzdot_dqd;
  r.A_cl.block(2 * n, 2 * n, m, m) = K.dzdot_dz;
  r.closed_loop_eigenvalues = sorted_eigenvalues(r.A_cl);
  for (const auto& c : r.coordinates) r.closed_loop_state.push_back(c);
  for (const auto& c : r.coordinates) r.closed_loop_state.push_back(c + "_dot");
  for (Eigen::Index k = 0; k < m; ++k) r.closed_loop_state.push_back(fmt::format("controller_state{}", k + 1));
  if (!r.failed.empty()) r.structural_verdict = structural_verdict(robot, r.failed);
  return r;
}

}  // namespace recoverdyn
