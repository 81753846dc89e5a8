// build_kernels: the robot's formulation chosen once, then the kernel families in header order
// (kernels/*.cpp).
#include "generator/codegen/kernel_builders.hpp"

#include "generator/codegen/kernels/families.hpp"
#include "generator/codegen/numeric_blocks.hpp"

#include <stdexcept>

namespace recoverdyn::codegen {

bool recursions_apply(const SymbolicDynamics& d) {
  return spatial_recursions_apply(d.kinematics) && !d.quasi_velocity_base &&
         (d.robot->base.mode == BaseMode::fixed || d.robot->base.mode == BaseMode::free_floating);
}

std::unique_ptr<Formulation> choose_formulation(KernelContext& context) {
  return recursions_apply(context.d) ? recursive_formulation(context) : lagrangian_formulation(context);
}

namespace {

RobotKernels build_all(KernelContext& c) {
  RobotKernels& r = c.result;
  r.free_floating = c.d.free_floating.has_value();
  r.christoffel = c.options.christoffel == GenerateOptions::Christoffel::always ||
                  (c.options.christoffel == GenerateOptions::Christoffel::automatic && c.n <= 4);
  r.support_sources.push_back(ldlt_source());
  if (!inertia_tree(c.d).empty()) r.support_sources.push_back(tree_ltdl_source());
  if (r.free_floating) {
    r.support_sources.push_back(free_floating_source());
    r.support_sources.push_back(christoffel_source());
  }
  std::unique_ptr<Formulation> formulation = choose_formulation(c);
  build_forces(c);
  if (r.free_floating)
    build_free_floating_dynamics(c, *formulation);
  else
    build_fixed_base_dynamics(*formulation);
  build_inverse_and_forward_dynamics(c, *formulation);
  build_kinematic_kernels(c);
  if (c.d.robot->base.mode == BaseMode::attitude_controlled) r.kernels.push_back(base_cm_kernel(c));

  bool all_actuated = true;
  for (const auto& coordinate : c.d.coordinates) all_actuated = all_actuated && coordinate.actuated;
  if (!r.flexible && all_actuated && c.n >= 2)
    build_failure_recovery(c);
  else
    r.notes.push_back("No failure-recovery kernels: paper 1 eqs. (9)-(12) need every coordinate actuated "
                      "by its own joint torque.");
  return r;
}

}  // namespace

RobotKernels build_kernels(const SymbolicDynamics& dynamics, const GenerateOptions& options) {
  KernelContext context(dynamics, options);
  if (options.kernels == GenerateOptions::Kernels::dynamics) {
    if (!dynamics_only_applies(*dynamics.robot))
      throw std::invalid_argument("--kernels dynamics: needs a rigid serial chain on a fixed or free-floating base");
    context.result.free_floating = dynamics.robot->base.mode == BaseMode::free_floating;
    recursive_dynamics_only(context);
    return context.result;
  }
  return build_all(context);
}

bool dynamics_only_applies(const RobotDescription& robot) {
  return (robot.base.mode == BaseMode::fixed || robot.base.mode == BaseMode::free_floating) && !robot.flexible();
}

SymbolicDynamics kinematic_dynamics(const RobotDescription& robot) {
  SymbolicDynamics d;
  d.robot = &robot;
  d.kinematics = build_kinematics(robot);
  d.coordinates = d.kinematics.coordinates();
  d.end_effector = d.kinematics.end_effector;
  return d;
}

}  // namespace recoverdyn::codegen
