// recoverdyn linearize ROBOT.yaml --q ... --qd ... [--tau ...] [--failed NAME] --json: A, B of
// x = (q, qd), xdot = (qd, FD(q, qd, tau)) at one state, the eigenvalues of A and the Kalman
// controllability of (A, B) (linearization.hpp). The inputs are the actuated coordinates less
// the failed joints (a failed joint swings freely: its torque is zero, paper 1 Sec. 2).
#include "generator/cli/linearize_command.hpp"

#include "generator/cli/cli_common.hpp"
#include "generator/cli/linearization.hpp"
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

int run_linearize(const LinearizeOptions& o) {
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
  const Eigen::MatrixXd& A = lin.A;
  const Eigen::MatrixXd& B = lin.B;
  std::vector<std::string> state, input_names;
  for (const auto& c : coordinates) state.push_back(c.name);
  for (const auto& c : coordinates) state.push_back(c.name + "_dot");
  for (std::size_t k : inputs) input_names.push_back(coordinates[k].name);
  nlohmann::json j;
  j["robot"] = robot.name;
  j["state"] = {{"x", state}, {"q", q}, {"qd", qd}, {"tau", tau}, {"qdd", lin.qdd}, {"inputs", input_names}, {"failed", o.failed}};
  j["A"] = rows_of(A);
  j["B"] = rows_of(B);
  j["eigenvalues"] = lin.eigenvalues;
  j["controllability_singular_values"] = lin.controllability_singular_values;
  j["rank"] = lin.rank;
  j["rank_tolerance"] = lin.rank_tolerance;
  j["controllability_time_scale"] = lin.time_scale;
  j["controllability_test"] =
      "Kalman [B, SB, ..., S^(2n-1) B], S = A / time_scale; rank: singular values > max(rows, cols) eps sigma_max";
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("robot {} linearized at q = [{}], qd = [{}], tau = [{}]; x = ({}), inputs ({})\n", robot.name,
                           fmt::join(q, ", "), fmt::join(qd, ", "), fmt::join(tau, ", "), fmt::join(state, ", "),
                           fmt::join(input_names, ", "));
  std::cout << "A =\n";
  for (const auto& row : rows_of(A)) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  std::cout << "B =\n";
  for (const auto& row : rows_of(B)) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  std::cout << "eigenvalues of A:\n";
  for (const auto& e : lin.eigenvalues) std::cout << fmt::format("  {:.12g} {:+.12g} i\n", e[0], e[1]);
  std::cout << fmt::format("Kalman singular values (A / {:.6g}) = [{:.6g}]\nrank {} of {} (tolerance {:.3g})\n",
                           lin.time_scale, fmt::join(lin.controllability_singular_values, ", "), lin.rank, 2 * n,
                           lin.rank_tolerance);
  return 0;
}

}  // namespace

void register_linearize(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<LinearizeOptions>();
  CLI::App* sub = app.add_subcommand("linearize", "A, B, eigenvalues and Kalman controllability of the linearization at one state");
  sub->add_option("robot", o->robot, "robot description (YAML)")->required();
  sub->add_option("--q", o->q, "coordinates, comma-separated (default 0)");
  sub->add_option("--qd", o->qd, "rates, comma-separated (default 0)");
  sub->add_option("--tau", o->tau, "generalized forces, comma-separated (default 0)");
  sub->add_option("--failed", o->failed, "a failed (free-swinging) joint: its input column is removed; repeatable");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->callback([o, &run] { run = [o] { return run_linearize(*o); }; });
}

}  // namespace recoverdyn::cli
