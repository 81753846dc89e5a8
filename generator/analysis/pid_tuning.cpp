#include "generator/analysis/pid_tuning.hpp"

#include "generator/analysis/analysis_error.hpp"

#include "generator/dynamics/numeric_evaluation.hpp"

#include <cmath>

namespace recoverdyn {

using namespace GiNaC;

namespace {
double value(const Parameter& p, const RobotDescription& robot) {
  return ex_to<numeric>(p.expr.subs(robot.default_substitution()).evalf()).to_double();
}
}  // namespace

std::vector<JointGains> tune_motor_pid(const SymbolicDynamics& d, const PidTuningOptions& o) {
  const RobotDescription& robot = *d.robot;
  if (!robot.flexible()) throw analysis::AnalysisInputError("the motor PID tuning needs a robot with motors on its joints (flexible joints)");
  if (!(o.w > 0) || !(o.a_over_w >= 5)) throw analysis::AnalysisInputError("the poles need w > 0 and a >= 5 w (eq. 37)");
  const std::size_t n = robot.links.size();
  const std::size_t offset = d.dof() - 2 * n;
  std::vector<double> q(d.dof(), 0.0), qd(d.dof(), 0.0);
  if (!o.q.empty()) {
    if (o.q.size() != n) throw analysis::AnalysisInputError("the configuration q needs one angle per joint (" + std::to_string(n) + ")");
    for (std::size_t i = 0; i < n; ++i) q[offset + i] = q[offset + n + i] = o.q[i];  // theta_m = q
  }
  DynamicsEvaluator evaluator(d);
  NumericDynamics values = evaluator.evaluate(q, qd);
  const double a = o.a_over_w * o.w, w = o.w;
  std::vector<JointGains> out;
  for (std::size_t i = 0; i < n; ++i) {
    const LinkDescription& link = robot.links[i];
    const MotorDescription& m = *link.motor;
    JointGains g;
    g.joint = link.joint_name;
    g.gear_ratio = value(m.gear_ratio, robot);
    g.stiffness = value(m.stiffness, robot);
    g.rotor_inertia = value(m.rotor_inertia, robot);
    if (o.inertia == "link") {
      double mass = value(link.inertial.mass, robot);
      double lx = value(link.inertial.com[0], robot), ly = value(link.inertial.com[1], robot);
      g.link_inertia = value(link.inertial.inertia[2], robot) + mass * (lx * lx + ly * ly);
    } else if (o.inertia == "chain") {
      g.link_inertia = values.H[offset + i][offset + i];
    } else {
      throw analysis::AnalysisInputError("the link inertia is 'chain' or 'link', not '" + o.inertia + "'");
    }
    double rotor = g.gear_ratio * g.gear_ratio * g.rotor_inertia;
    g.effective_inertia = rotor + g.link_inertia;                                              // (36b)
    g.effective_damping = g.gear_ratio * g.gear_ratio * o.motor_viscous + o.link_viscous;      // (36c)
    g.kp = (2 * a * w + w * w) * g.effective_inertia / g.gear_ratio;                          // (38a)
    g.kd = ((a + 2 * w) * g.effective_inertia - g.effective_damping) / g.gear_ratio;          // (38b)
    g.ki = a * w * w * g.effective_inertia / g.gear_ratio;                                    // (38c)
    double reduced = rotor * g.link_inertia / (rotor + g.link_inertia);                       // (39c)
    g.resonance = std::sqrt(g.stiffness / reduced);                                            // (39b)
    g.resonance_ok = w < g.resonance / 5;                                                      // (39a)
    g.settling_ok = o.settling_time <= 0 || 6 / o.settling_time < w;
    out.push_back(g);
  }
  return out;
}

}  // namespace recoverdyn
