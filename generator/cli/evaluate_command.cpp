// recoverdyn evaluate ROBOT.yaml --q ... --qd ... --json: numeric values of the model at one state.
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>

namespace recoverdyn::cli {

namespace {

struct EvaluateOptions {
  std::string robot;
  std::string q, qd;
  bool json = false;
  std::vector<std::string> set;
};

void require_finite(const std::vector<double>& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::runtime_error(std::string("non-finite ") + what + " (singular configuration?)");
}

int run_evaluate(const EvaluateOptions& o) {
  RobotDescription robot = read_robot_description(o.robot);
  auto overrides = parse_overrides(o.set);
  apply_overrides(robot, overrides);
  // Numbers only, so never the symbolic H: rigid chains on fixed and free-floating bases are
  // evaluated from the recursions (O(n^2)); the other models from the symbolic model on a tape,
  // with C qd differentiated numerically there (no Christoffel symbols, cubic in n).
  std::unique_ptr<RecursiveEvaluator> recursive;
  std::unique_ptr<SymbolicDynamics> symbolic;
  std::unique_ptr<DynamicsEvaluator> evaluator;
  const std::vector<Coordinate>* coordinates = nullptr;
  if (recursive_evaluation_applies(robot)) {
    recursive = std::make_unique<RecursiveEvaluator>(robot);
    coordinates = &recursive->coordinates();
  } else {
    symbolic = std::make_unique<SymbolicDynamics>(derive_dynamics(robot, DerivationOptions{false}));
    evaluator = std::make_unique<DynamicsEvaluator>(*symbolic);
    coordinates = &symbolic->coordinates;
  }
  const std::size_t n = coordinates->size();
  std::vector<double> q = o.q.empty() ? std::vector<double>(n, 0.0) : parse_value_list(o.q, "--q");
  std::vector<double> qd = o.qd.empty() ? std::vector<double>(n, 0.0) : parse_value_list(o.qd, "--qd");
  std::string names;
  for (const auto& c : *coordinates) names += (names.empty() ? "" : ", ") + c.name;
  if (q.size() != n) throw UsageError(fmt::format("--q: expected {} values ({}), got {}", n, names, q.size()));
  if (qd.size() != n) throw UsageError(fmt::format("--qd: expected {} values ({}), got {}", n, names, qd.size()));
  NumericDynamics r = recursive ? recursive->evaluate(q, qd) : evaluator->evaluate(q, qd);
  for (const auto& row : r.H) require_finite(row, "inertia matrix");
  require_finite(r.bias, "bias");
  if (r.base_angular_velocity) require_finite(*r.base_angular_velocity, "base velocity");

  nlohmann::json j;
  j["robot"] = robot.name;
  j["coordinates"] = r.coordinates;
  j["q"] = q;
  j["qd"] = qd;
  j["H"] = r.H;
  j["bias"] = r.bias;
  j["kinetic_energy"] = r.kinetic_energy;
  j["end_effector"] = r.end_effector;
  if (r.gravity) j["gravity"] = *r.gravity;
  if (r.base_angular_velocity) {
    if (robot.geometry == Geometry::planar) j["base_angular_velocity"] = (*r.base_angular_velocity)[0];
    else j["base_angular_velocity"] = *r.base_angular_velocity;
    j["base_linear_velocity"] = *r.base_linear_velocity;
    j["base_velocity_frame"] = "base";
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("robot {} at q = [{}], qd = [{}] ({})\n", robot.name, fmt::join(q, ", "), fmt::join(qd, ", "), names);
    std::cout << "H =\n";
    for (const auto& row : r.H) std::cout << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
    std::cout << fmt::format("bias C(q,qd) qd = [{:.12g}]\n", fmt::join(r.bias, ", "));
    std::cout << fmt::format("kinetic energy = {:.12g}\n", r.kinetic_energy);
    if (r.gravity) std::cout << fmt::format("gravity g(q) = [{:.12g}]\n", fmt::join(*r.gravity, ", "));
    if (r.base_angular_velocity) {
      std::cout << fmt::format("base angular velocity (base frame) = [{:.12g}]\n", fmt::join(*r.base_angular_velocity, ", "));
      std::cout << fmt::format("base linear velocity (base frame) = [{:.12g}]\n", fmt::join(*r.base_linear_velocity, ", "));
    }
  }
  return 0;
}

}  // namespace

void register_evaluate(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand("evaluate", "Numeric H, bias, kinetic energy (and base velocity) at one state");
  sub->add_option("robot", o->robot, "robot description (YAML)")->required();
  sub->add_option("--q", o->q, "coordinates, comma-separated (rad, m)");
  sub->add_option("--qd", o->qd, "rates, comma-separated (rad/s, m/s)");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->callback([o, &run] { run = [o] { return run_evaluate(*o); }; });
}

}  // namespace recoverdyn::cli
