// recoverdyn's side of a cross-validation: the description read from YAML, its symbolic
// dynamics, the DynamicsEvaluator (exact expressions on a tape, evaluated in doubles), and the
// generated kernels when generated/ holds this robot.
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/dynamics/numeric_evaluation.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "runtime/model/kernel_table.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <memory>
#include <string>

namespace recoverdyn::peers {

class ReferenceRobot {
 public:
  explicit ReferenceRobot(const std::string& yaml_path);
  const RobotDescription& description() const { return *description_; }
  const SymbolicDynamics& dynamics() const { return *dynamics_; }
  const DynamicsEvaluator& evaluator() const { return *evaluator_; }
  const PeerRobot& peer_model() const { return peer_model_; }
  // nullptr unless generated/ holds kernels for this robot name.
  const runtime::KernelTable* kernels() const { return kernels_; }

 private:
  std::unique_ptr<RobotDescription> description_;  // dynamics_ points into it
  std::unique_ptr<SymbolicDynamics> dynamics_;
  std::unique_ptr<DynamicsEvaluator> evaluator_;
  PeerRobot peer_model_;
  const runtime::KernelTable* kernels_ = nullptr;
};

// robots/<name>.yaml or tests/peers/data/<name>.yaml, derived once per test run.
const ReferenceRobot& reference_robot(const std::string& name);

}  // namespace recoverdyn::peers
