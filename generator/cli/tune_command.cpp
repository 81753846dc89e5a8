// recoverdyn tune ROBOT.yaml [--w 0.1] [--a-over-w 5] [--q ...] [--json]: model-based gains of the
// motor-side PID of paper 2 (eqs. 34-39), compared with the paper's gains (40) for its robot.
#include "generator/analysis/analysis_error.hpp"
#include "generator/analysis/pid_tuning.hpp"
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace recoverdyn::cli {

namespace {

struct TuneOptions {
  std::string robot;
  PidTuningOptions pid;
  std::string q;
  bool json = false;
  std::vector<std::string> set;
};

int run_tune(TuneOptions o) {
  RobotDescription robot = read_robot_description(o.robot);
  apply_overrides(robot, parse_overrides(o.set));
  SymbolicDynamics d = derive_dynamics(robot);
  if (!o.q.empty()) o.pid.q = parse_value_list(o.q, "--q");
  std::vector<JointGains> gains;
  try {
    gains = tune_motor_pid(d, o.pid);
  } catch (const analysis::AnalysisInputError& e) {
    throw UsageError(std::string("tune: ") + e.what());  // the command's context for the library's reason
  }
  if (o.json) {
    nlohmann::json j;
    j["robot"] = robot.name;
    j["w"] = o.pid.w;
    j["a"] = o.pid.a_over_w * o.pid.w;
    j["inertia"] = o.pid.inertia;
    for (const auto& g : gains)
      j["joints"].push_back({{"joint", g.joint}, {"I_L", g.link_inertia}, {"I_e", g.effective_inertia},
                             {"b_e", g.effective_damping}, {"kp", g.kp}, {"kd", g.kd}, {"ki", g.ki},
                             {"omega_res", g.resonance}, {"resonance_ok", g.resonance_ok}, {"settling_ok", g.settling_ok}});
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("Motor-side PID gains for {} (paper 2 eqs. 36-39), poles (s + {:.4g})(s + {:.4g})^2, I_L = {}\n\n",
                           robot.name, o.pid.a_over_w * o.pid.w, o.pid.w, o.pid.inertia == "chain" ? "joint's diagonal inertia at q" : "link about its joint");
  std::cout << fmt::format("{:<8} {:>12} {:>12} {:>9} {:>10} {:>10} {:>10} {:>12}  {}\n", "joint", "I_L", "I_e", "b_e", "kp", "kd", "ki",
                           "omega_res", "w < omega_res/5 (39a)");
  for (const auto& g : gains)
    std::cout << fmt::format("{:<8} {:>12.6g} {:>12.6g} {:>9.4g} {:>10.4g} {:>10.4g} {:>10.4g} {:>12.5g}  {}\n", g.joint,
                             g.link_inertia, g.effective_inertia, g.effective_damping, g.kp, g.kd, g.ki, g.resonance,
                             g.resonance_ok ? "yes" : "NO: resonance would be excited");
  if (robot.name == "np2015_flexible_planar")
    std::cout << "\nPaper 2 eq. (40): Kp = diag(26.4, 5.5), Kd = diag(167.9, 34.9), Ki = diag(1.2, 0.25). Those "
                 "gains correspond to w = 0.1 rad/s, a = 5w, I_e/n = 240 and 50 kg m^2 (I_e = 12000 and 2500 kg m^2) "
                 "and b_e of about 5 Nms/rad; the paper does not say which configuration or inertia it used.\n";
  return 0;
}

}  // namespace

void register_tune(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* sub = app.add_subcommand("tune", "Model-based motor PID gains for flexible joints (paper 2 eqs. 34-39)");
  sub->add_option("robot", o->robot, "robot description with motors (YAML)")->required();
  sub->add_option("--w", o->pid.w, "desired double closed-loop pole w (rad/s)");
  sub->add_option("--a-over-w", o->pid.a_over_w, "third pole a as a multiple of w (>= 5)");
  sub->add_option("--q", o->q, "joint angles where the link inertias are taken (rad, comma-separated)");
  sub->add_option("--inertia", o->pid.inertia, "link-side inertia: chain (default) or link");
  sub->add_option("--bm", o->pid.motor_viscous, "motor viscous friction b_m (Nms/rad)");
  sub->add_option("--bl", o->pid.link_viscous, "link viscous friction b_L (Nms/rad)");
  sub->add_option("--settling-time", o->pid.settling_time, "settling time t_s for the check 6/t_s < w (s)");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->callback([o, &run] { run = [o] { return run_tune(*o); }; });
}

}  // namespace recoverdyn::cli
