// Simulation scenarios (docs/scenario_format.md): a YAML file naming the robot description, the
// failed joints, the controller and its gains, set points, the initial state (radians, or
// degrees with an explicit _deg suffix), the duration, the integrator and its tolerances and
// the output period. Errors carry file, line and field like robot-description errors.
#pragma once

#include "runtime/control/feedback_linearization_controller.hpp"
#include "runtime/control/motor_pid_controller.hpp"
#include "runtime/control/pd_controller.hpp"
#include "runtime/control/recovery_controller.hpp"
#include "runtime/model/kernel_table.hpp"
#include "runtime/simulation/simulator.hpp"
#include "support/input_error.hpp"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace recoverdyn::runtime {

// A scenario the runtime cannot run, at "file:line: field: reason" (a user-input error: exit
// status 2 in the CLI).
class ScenarioError : public InputError {
 public:
  using InputError::InputError;
};

enum class ControlLaw { none, pd, recovery, motor_pid, feedback_linearization };

// Paper 2 references: a joint-space quintic (Example 1) or an end-effector circle on a
// free-floating base (Example 2).
struct ReferenceSpec {
  enum class Kind { none, quintic, circle } kind = Kind::none;
  JointQuintic quintic;      // link coordinates
  CirclePath circle;
  double theta0 = 0;         // circle: initial base attitude
  double path_gain = 0;      // circle: k_path (1/s)
  double singular_threshold = 1e-6;
};

struct Scenario {
  std::string file;         // the scenario file as given
  std::string name;         // `scenario`, default: the file's stem
  std::string description;
  std::string robot_file;   // resolved path of the robot description
  std::string robot_name;   // its `robot` field: the kernel table's name
  const KernelTable* kernels = nullptr;
  // `parameters:` values of the robot's design parameters for this run, in file order
  // (apply_parameters sets them on a model; the kernels take them at every call).
  std::vector<std::pair<std::string, double>> parameters;
  std::vector<std::string> failed_joints;
  ControlLaw law = ControlLaw::none;
  std::vector<PdTerm> pd_terms;  // law == pd
  RecoveryGains recovery;        // law == recovery
  MotorPidGains motor_pid;                             // law == motor_pid (paper 2 eqs. 34, 41b)
  FeedbackLinearizationGains feedback_linearization;   // law == feedback_linearization (eq. 45)
  ReferenceSpec reference;                             // paper 2 laws
  SimulationSetup setup;
};

// What a lookup is asked for: the description's `robot` name and the description file (so a
// lookup may compile a robot that is not built in, generator/compile/robot_cache.hpp). Converts
// to the name, so a lookup by name alone is a function of `const std::string&`. For a bare URDF
// (`robot: arm.urdf`) the name is empty: only the file's reader knows it, so such a robot is
// always built from the file (never matched to a built-in robot by name) and the scenario takes
// its name from the table.
struct RobotReference {
  std::string name;
  std::string file;
  operator const std::string&() const { return name; }
};
using KernelLookup = std::function<const KernelTable*(const RobotReference& robot)>;

// Reads and validates a scenario; robot kernels are looked up by name through `lookup` (the
// caller's robots, e.g. a KernelRegistry; the runtime has no list of its own). Throws ScenarioError.
Scenario load_scenario(const std::string& path, const KernelLookup& lookup);
Scenario parse_scenario(const std::string& text, const std::string& file, const KernelLookup& lookup);

// Sets the scenario's `parameters:` on a model of its robot.
void apply_parameters(const Scenario& scenario, RobotModel& model);

// The controller the scenario describes, over `model` (which must outlive it).
std::unique_ptr<Controller> make_controller(const Scenario& scenario, const RobotModel& model);

}  // namespace recoverdyn::runtime
