// recoverdyn linearize ROBOT.yaml --q ... --qd ... [--tau ...] [--failed NAME] --json: A, B of
// x = (q, qd), xdot = (qd, FD(q, qd, tau)) at one state, the eigenvalues of A and the Kalman
// controllability of (A, B) (linearization.hpp). The inputs are the actuated coordinates less
// the failed joints (a failed joint swings freely: its torque is zero, paper 1 Sec. 2).
// recoverdyn linearize SCENARIO.yaml --at T [--json]: the same at the state the scenario reaches
// at t = T, plus the closed loop of its controller and analyze's structural verdict of its
// failure (scenario_linearization.hpp).
#include "generator/cli/linearize_command.hpp"

#include "generator/cli/cli_common.hpp"
#include "generator/cli/linearization.hpp"
#include "generator/cli/scenario_linearization.hpp"
#include "generator/description/description_reader.hpp"

#include <Eigen/Dense>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

namespace recoverdyn::cli {

namespace {

struct LinearizeOptions {
  std::string robot;
  std::string q, qd, tau;
  std::vector<std::string> failed;
  bool json = false;
  std::vector<std::string> set;
  std::string at;  // a scenario's time: the positional argument is a scenario
};

std::vector<double> vector_option(const std::string& text, const char* option, std::size_t n, const std::string& names) {
  if (text.empty()) return std::vector<double>(n, 0.0);
  std::vector<double> v = parse_value_list(text, option);
  if (v.size() != n) throw UsageError(fmt::format("{}: expected {} values ({}), got {}", option, n, names, v.size()));
  return v;
}

std::vector<std::vector<double>> rows_of(const Eigen::MatrixXd& m) {
  std::vector<std::vector<double>> out(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out[static_cast<std::size_t>(i)].push_back(m(i, j));
  return out;
}

// Indices of the working inputs: actuated coordinates that are not named by --failed.
std::vector<std::size_t> working_inputs(const std::vector<Coordinate>& coordinates, const std::vector<std::string>& failed,
                                        const std::string& names) {
  for (const auto& name : failed) {
    auto it = std::find_if(coordinates.begin(), coordinates.end(), [&](const Coordinate& c) { return c.name == name; });
    if (it == coordinates.end()) throw UsageError(fmt::format("--failed: no coordinate named '{}' ({})", name, names));
    if (!it->actuated) throw UsageError(fmt::format("--failed: '{}' is not actuated", name));
  }
  std::vector<std::size_t> inputs;
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (coordinates[i].actuated && std::find(failed.begin(), failed.end(), coordinates[i].name) == failed.end())
      inputs.push_back(i);
  return inputs;
}

// The keys of both forms: the open-loop linearization at one state.
nlohmann::json linearization_json(const Linearization& lin, const std::vector<std::string>& state,
                                  const std::vector<double>& q, const std::vector<double>& qd,
                                  const std::vector<double>& tau, const std::vector<std::string>& inputs,
                                  const std::vector<std::string>& failed) {
  nlohmann::json j;
  j["state"] = {{"x", state}, {"q", q}, {"qd", qd}, {"tau", tau}, {"qdd", lin.qdd}, {"inputs", inputs}, {"failed", failed}};
  j["A"] = rows_of(lin.A);
  j["B"] = rows_of(lin.B);
  j["eigenvalues"] = lin.eigenvalues;
  j["controllability_singular_values"] = lin.controllability_singular_values;
  j["rank"] = lin.rank;
  j["rank_tolerance"] = lin.rank_tolerance;
  j["controllability_time_scale"] = lin.time_scale;
  j["controllability_test"] =
      "Kalman [B, SB, ..., S^(2n-1) B], S = A / time_scale; rank: singular values > max(rows, cols) eps sigma_max";
  return j;
}

void print_linearization(const Linearization& lin, std::size_t states);

int run_linearize_scenario(const LinearizeOptions& o) {
  const std::vector<std::pair<bool, const char*>> state_options{
      {!o.q.empty(), "--q"}, {!o.qd.empty(), "--qd"}, {!o.tau.empty(), "--tau"}, {!o.failed.empty(), "--failed"},
      {!o.set.empty(), "--set"}};
  for (const auto& [given, option] : state_options)
    if (given) throw UsageError(fmt::format("{}: a scenario (--at) sets the state, failures and parameters itself", option));
  const std::vector<double> at = parse_value_list(o.at, "--at");
  if (at.size() != 1) throw UsageError("--at: expected one time (s)");
  ScenarioLinearization r;
  try {
    r = linearize_scenario(o.robot, at[0], [&](const std::string& line) {
      if (!o.json) std::cerr << line << "\n";
    });
  } catch (const std::domain_error& e) {
    std::cerr << "recoverdyn: the linearization does not exist at t = " << at[0] << " s: " << e.what() << "\n";
    return 3;
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    std::cerr << "recoverdyn: " << e.what() << "\n";
    return 3;
  }
  std::vector<std::string> state(r.closed_loop_state.begin(), r.closed_loop_state.begin() + 2 * static_cast<long>(r.q.size()));
  nlohmann::json j = linearization_json(r.open_loop, state, r.q, r.qd, r.tau, r.inputs, r.failed);
  j["robot"] = r.robot;
  j["scenario"] = r.scenario;
  j["at"] = r.at;
  j["state"]["z"] = r.z;
  j["controller"] = r.controller;
  j["closed_loop_state"] = r.closed_loop_state;
  j["A_cl"] = rows_of(r.A_cl);
  j["closed_loop_eigenvalues"] = r.closed_loop_eigenvalues;
  j["controller_jacobian"] = r.exact_control_jacobian ? "exact" : "central differences of the control law";
  if (r.structural_verdict) {
    const StructuralVerdict& v = *r.structural_verdict;
    j["structural_verdict"] = {{"failed", v.failed},
                               {"verdict", v.verdict},
                               {"reason", v.reason},
                               {"equations", v.equations},
                               {"method", {{"coupling", v.coupling_method}, {"ignorability", v.ignorability_method}}}};
  } else {
    j["structural_verdict"] = nullptr;
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("scenario {} ({}) at t = {:.6g} s: q = [{}], qd = [{}], tau = [{}]; inputs ({})\n", r.scenario,
                           r.robot, r.at, fmt::join(r.q, ", "), fmt::join(r.qd, ", "), fmt::join(r.tau, ", "),
                           fmt::join(r.inputs, ", "));
  print_linearization(r.open_loop, state.size());
  std::cout << fmt::format("closed loop of {} over ({}) [controller Jacobian: {}]:\n", r.controller,
                           fmt::join(r.closed_loop_state, ", "), j["controller_jacobian"].get<std::string>());
  for (const auto& row : rows_of(r.A_cl)) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  std::cout << "eigenvalues of A_cl:\n";
  for (const auto& e : r.closed_loop_eigenvalues) std::cout << fmt::format("  {:.12g} {:+.12g} i\n", e[0], e[1]);
  if (r.structural_verdict)
    std::cout << fmt::format("structural verdict (analyze) for failed {}: {} [{}; {}]\n",
                             fmt::join(r.structural_verdict->failed, ", "), r.structural_verdict->verdict,
                             r.structural_verdict->coupling_method, r.structural_verdict->ignorability_method);
  return 0;
}

int run_linearize(const LinearizeOptions& o) {
  if (!o.at.empty()) return run_linearize_scenario(o);
  RobotDescription robot = read_robot_description(o.robot);
  apply_overrides(robot, parse_overrides(o.set));
  const DynamicsDerivatives derivatives(robot);
  const auto& coordinates = derivatives.coordinates();
  const std::size_t n = coordinates.size();
  std::string names;
  for (const auto& c : coordinates) names += (names.empty() ? "" : ", ") + c.name;
  const std::vector<double> q = vector_option(o.q, "--q", n, names);
  const std::vector<double> qd = vector_option(o.qd, "--qd", n, names);
  const std::vector<double> tau = vector_option(o.tau, "--tau", n, names);
  const std::vector<std::size_t> inputs = working_inputs(coordinates, o.failed, names);
  Linearization lin;
  try {
    lin = linearize(derivatives, q, qd, tau, inputs);
  } catch (const std::domain_error& e) {
    throw UsageError(std::string("--q: ") + e.what());
  }
  std::vector<std::string> state, input_names;
  for (const auto& c : coordinates) state.push_back(c.name);
  for (const auto& c : coordinates) state.push_back(c.name + "_dot");
  for (std::size_t k : inputs) input_names.push_back(coordinates[k].name);
  nlohmann::json j = linearization_json(lin, state, q, qd, tau, input_names, o.failed);
  j["robot"] = robot.name;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("robot {} linearized at q = [{}], qd = [{}], tau = [{}]; x = ({}), inputs ({})\n", robot.name,
                           fmt::join(q, ", "), fmt::join(qd, ", "), fmt::join(tau, ", "), fmt::join(state, ", "),
                           fmt::join(input_names, ", "));
  print_linearization(lin, 2 * n);
  return 0;
}

void print_linearization(const Linearization& lin, std::size_t states) {
  std::cout << "A =\n";
  for (const auto& row : rows_of(lin.A)) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  std::cout << "B =\n";
  for (const auto& row : rows_of(lin.B)) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  std::cout << "eigenvalues of A:\n";
  for (const auto& e : lin.eigenvalues) std::cout << fmt::format("  {:.12g} {:+.12g} i\n", e[0], e[1]);
  std::cout << fmt::format("Kalman singular values (A / {:.6g}) = [{:.6g}]\nrank {} of {} (tolerance {:.3g})\n",
                           lin.time_scale, fmt::join(lin.controllability_singular_values, ", "), lin.rank, states,
                           lin.rank_tolerance);
}

}  // namespace

void register_linearize(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<LinearizeOptions>();
  CLI::App* sub = app.add_subcommand("linearize", "A, B, eigenvalues and Kalman controllability of the linearization at one state");
  sub->add_option("robot", o->robot, "robot description (YAML), or a scenario with --at")->required();
  sub->add_option("--q", o->q, "coordinates, comma-separated (default 0)");
  sub->add_option("--qd", o->qd, "rates, comma-separated (default 0)");
  sub->add_option("--tau", o->tau, "generalized forces, comma-separated (default 0)");
  sub->add_option("--failed", o->failed, "a failed (free-swinging) joint: its input column is removed; repeatable");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->add_option("--at", o->at, "the positional file is a scenario: simulate it to this time (s) and linearize there, "
                                 "open and closed loop");
  sub->callback([o, &run] { run = [o] { return run_linearize(*o); }; });
}

}  // namespace recoverdyn::cli
