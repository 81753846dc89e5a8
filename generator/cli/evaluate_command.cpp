// recoverdyn evaluate ROBOT.yaml --q ... --qd ... [--derivatives [--qdd ...] [--tau ...]] --json: numeric
// values of the model at one state (and its exact first partials).
#include "generator/cli/cli_common.hpp"
#include "generator/cli/dynamics_derivatives.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/recursive_evaluation.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

namespace recoverdyn::cli {

namespace {

struct EvaluateOptions {
  std::string robot;
  std::string q, qd, qdd, tau;
  bool json = false;
  bool derivatives = false;
  std::vector<std::string> set;
};

void require_finite(const std::vector<double>& v, const char* what) {
  for (double x : v)
    if (!std::isfinite(x)) throw std::runtime_error(std::string("non-finite ") + what + " (singular configuration?)");
}

std::vector<double> vector_option(const std::string& text, const char* option, std::size_t n, const std::string& names) {
  if (text.empty()) return std::vector<double>(n, 0.0);
  std::vector<double> v = parse_value_list(text, option);
  if (v.size() != n) throw UsageError(fmt::format("{}: expected {} values ({}), got {}", option, n, names, v.size()));
  return v;
}

// --derivatives: exact partials of the inverse dynamics at --qdd and of the forward dynamics at
// --tau (dynamics_derivatives.hpp), added to the JSON object and the text.
void add_derivatives(const RobotDescription& robot, const EvaluateOptions& o, const std::vector<double>& q,
                     const std::vector<double>& qd, const std::string& names, nlohmann::json& j, std::ostream& text) {
  const DynamicsDerivatives derivatives(robot);
  const std::size_t n = derivatives.dof();
  const std::vector<double> qdd = vector_option(o.qdd, "--qdd", n, names);
  const std::vector<double> tau = vector_option(o.tau, "--tau", n, names);
  const InverseDynamicsDerivatives id = derivatives.inverse(q, qd, qdd);
  ForwardDynamicsDerivatives fd;
  try {
    fd = derivatives.forward(q, qd, tau);
  } catch (const std::domain_error& e) {
    throw UsageError(std::string("--q: ") + e.what());
  }
  const std::pair<const char*, const Matrix*> blocks[] = {{"dtau_dq", &id.dtau_dq}, {"dtau_dqd", &id.dtau_dqd},
      {"dqdd_dq", &fd.dqdd_dq}, {"dqdd_dqd", &fd.dqdd_dqd}, {"dqdd_dtau", &fd.dqdd_dtau}};
  for (const auto& [key, m] : blocks) {
    for (const auto& row : *m) require_finite(row, key);
    j[key] = *m;
    text << key << " =\n";
    for (const auto& row : *m) text << fmt::format("  [{:.12g}]\n", fmt::join(row, ", "));
  }
  j["qdd"] = qdd;
  j["tau"] = tau;
  j["tau_at_qdd"] = id.tau;
  j["qdd_at_tau"] = fd.qdd;
  text << fmt::format("tau at qdd = [{:.12g}]\nqdd at tau = [{:.12g}]\n", fmt::join(id.tau, ", "), fmt::join(fd.qdd, ", "));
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
  std::ostringstream derivative_text;
  if (o.derivatives) add_derivatives(robot, o, q, qd, names, j, derivative_text);
  else if (!o.qdd.empty() || !o.tau.empty()) throw UsageError("--qdd, --tau: only with --derivatives");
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
    std::cout << derivative_text.str();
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
  sub->add_option("--qdd", o->qdd, "accelerations for --derivatives' dtau_dq, dtau_dqd (default 0)");
  sub->add_option("--tau", o->tau, "generalized forces for --derivatives' dqdd_* (default 0)");
  sub->add_flag("--derivatives", o->derivatives, "add the exact partials of the inverse and forward dynamics");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->callback([o, &run] { run = [o] { return run_evaluate(*o); }; });
}

}  // namespace recoverdyn::cli
