// The simulator over a generated robot: the full model (all coordinates; failed joints get
// tau_i = 0 exactly), a controller, sampled output at a user period, and monitors logged with
// the state:
//   kinetic_energy   T = 1/2 qd^T H qd (the kernel's own T)
//   power_balance    dT/dt + dV/dt - tau.qd at the sample (dT/dt by a central difference of the
//                    T kernel along (qd, qdd)): zero when T, H, b and the applied tau agree
//   energy_balance   T + V - T(0) - V(0) - W, W = integral of tau.qd integrated with the state:
//                    zero to integrator tolerance
//   angular_momentum (free-floating with a full_mass_matrix kernel) the system's angular
//                    momentum from the full floating-base model, independent of the base-velocity
//                    map that enforces it: stays at its initial value 0; momentum_scale is the
//                    largest single contribution to it (for relative errors)
// Free-floating bases integrate their attitude from the base angular velocity: the planar angle
// theta0, or a unit quaternion (w, x, y, z) for spatial bases, held on the unit sphere by a
// constraint-stabilising term (see simulator.cpp) and reported normalised. Inertial positions of
// the base CM, of every link-frame origin and of the end effector are reported with the system
// CM at the origin (r = R0 (p_base_frame + base_cm_from_system_cm)).
#pragma once

#include "runtime/control/controller.hpp"
#include "runtime/control/stateful_controller.hpp"
#include "runtime/integration/integrator.hpp"
#include "runtime/integration/stiff_integrator.hpp"
#include "runtime/model/robot_model.hpp"

#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

namespace recoverdyn::runtime {

struct SimulationSetup {
  std::vector<int> failed_joints;  // coordinate indices with tau = 0
  Vector q0, qd0;                  // initial coordinates and rates (dof each)
  double base_angle0 = 0;          // planar free-floating: theta0(0), rad
  Eigen::Quaterniond base_attitude0 = Eigen::Quaterniond::Identity();  // spatial free-floating
  double duration = 1;
  double output_period = 0.01;
  IntegratorSettings integrator;
  // Rate (1/s) at which a quaternion's norm error decays (constraint stabilisation).
  double quaternion_stabilization = 1.0;
  // A stiff method (rosenbrock4 or CVODE BDF) instead of `integrator` when stiff.enabled.
  StiffIntegratorSettings stiff;
};

struct SimulationResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // one per sample time
  bool completed = true;
  std::string stop_reason;  // why the run ended early (controller singular, H singular, ...)
  std::size_t rhs_evaluations = 0;
  std::size_t jacobian_evaluations = 0;  // rosenbrock4: step attempts; CVODE: Jacobian updates
  bool analytic_jacobian = false;        // stiff methods: the exact closed-loop Jacobian was used
  std::size_t steps = 0;                 // accepted integrator steps
  std::size_t rejected_steps = 0;        // stiff methods: failed step attempts
  double wall_seconds = 0;               // integration wall time (for reports, never asserted)
  std::vector<double> final_state;       // the ODE state reached (closed_loop_derivative's layout)
  // Column index by name; throws std::out_of_range when absent.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  // One column as a vector.
  std::vector<double> series(const std::string& name) const;
};

using ProgressCallback = std::function<void(double t, double t_end)>;

class Simulator {
 public:
  // Throws std::invalid_argument for inconsistent setups (sizes, indices: the caller's bug) and
  // SetupError (runtime/setup_error.hpp) for a base the simulator does not support.
  Simulator(const RobotModel& model, const Controller& controller, SimulationSetup setup);
  std::vector<std::string> column_names() const;
  SimulationResult run(const ProgressCallback& progress = {}) const;

  // Joint torques actually applied at a state: the controller's, with tau_i = 0 for failed
  // joints. Returns the controller's status.
  ControlResult applied_torque(double t, const Vector& q, const Vector& qd, Vector& tau) const;
  // The same with the controller's states z (empty for a law without states).
  ControlResult applied_torque(double t, const Vector& q, const Vector& qd, const Vector& z, Vector& tau) const;

  // The closed-loop ODE the run integrates (numerics: Jacobian spectra and stiff-solver
  // diagnostics): its initial state, and its right-hand side (throws std::runtime_error where the
  // run would stop: controller singular, H singular).
  OdeState initial_state() const;
  void closed_loop_derivative(const OdeState& x, OdeState& dxdt, double t) const;
  // Its exact Jacobian df/dx (state_size square) and df/dt (closed_loop_jacobian.cpp: the robot's
  // partials and the controller's by the chain rule); throws std::runtime_error as above.
  void closed_loop_jacobian(const OdeState& x, double t, Matrix& J, OdeState& dfdt) const;
  // Whether a stiff run uses closed_loop_jacobian: integrator.jacobian analytic, or by default
  // (automatic) where it is exact, i.e. the table has the emitted derivative kernels and the law
  // exact partials (PD, motor / attitude PID). The recovery law (12) and the feedback
  // linearization (45) are differenced inside it; on Example 2 (45) CVODE with that Jacobian ran
  // into a cascade of error-test failures at t = 52-55 s (bench/README.md), so they keep the
  // solvers' own differences unless asked.
  bool analytic_jacobian_used() const;
  // The controller's states z in an ODE state (empty for a law without states).
  Vector controller_state(const OdeState& x) const;

 private:
  enum class Attitude { none, planar_angle, quaternion };
  const RobotModel& model_;
  const Controller& controller_;
  SimulationSetup setup_;
  Attitude attitude_ = Attitude::none;
  int attitude_size_ = 0;
  int planar_floating_x_ = -1, planar_floating_y_ = -1, planar_floating_theta_ = -1;
  // Controller states (after the work integral) and flexible-joint / attitude-controlled
  // outputs.
  const StatefulController* stateful_ = nullptr;
  int controller_states_ = 0;
  int attitude_coordinate_ = -1;  // attitude-controlled base: index of theta0
  std::size_t controller_offset() const { return static_cast<std::size_t>(2 * model_.dof() + attitude_size_ + 1); }

  std::size_t state_size() const;
  void derivative(const OdeState& x, OdeState& dxdt, double t) const;
  void jacobian(const OdeState& x, double t, Matrix& J, OdeState& dfdt) const;
  std::vector<double> sample(const OdeState& x, double t, double energy0) const;
};

}  // namespace recoverdyn::runtime
