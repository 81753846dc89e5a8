// The two ways the dynamics kernels are derived, chosen once per robot (choose_formulation):
//   Lagrangian   from the symbolic model of generator/dynamics (H, the Christoffel symbols, the
//                momentum derivatives), any base, rotors and flexible joints included;
//   recursive    O(n) spatial recursions over the chain (composite rigid body algorithm,
//                recursive Newton-Euler, SpatialRecursions), for rigid serial chains on a fixed
//                or free-floating base.
// Each method builds the kernels (and private helpers) of one quantity into the context; the
// family builders (dynamics.cpp, free_floating.cpp) call them in a fixed order and add what the
// two have in common.
#pragma once

#include "generator/codegen/kernels/kernel_context.hpp"

#include <memory>

namespace recoverdyn::codegen {

// The base twist placeholders of a free-floating base and their program inputs.
struct BaseTwist {
  std::vector<GiNaC::ex> symbols;
  std::vector<ProgramInput> inputs;
};

class Formulation {
 public:
  virtual ~Formulation() = default;

  // ---- Fixed base (or a floating base in quasi-velocities).
  virtual void mass_matrix_and_bias() = 0;        // mass_matrix, bias
  virtual void coriolis() = 0;                    // coriolis_matrix, christoffel (where asked)
  virtual void inertia_and_bias() = 0;            // helper: H and C qd from one program (for dynamics())
  virtual void kinetic_energy() = 0;
  virtual void momentum() = 0;
  // The inverse_dynamics kernel (and the drive model's) when this formulation has its own;
  // false: the family builds it from inertia_and_bias.
  virtual bool inverse_dynamics() = 0;

  // ---- Free-floating base (paper 1 eqs. A2-A4, zero momentum), base twist first.
  virtual void full_mass_matrix(const BaseTwist& twist) = 0;
  // mass_matrix (H*), the helper inertia_and_bias (H*, C* qd) and bias.
  virtual void reduced_dynamics(const BaseTwist& twist) = 0;
  // The full inertia and its derivatives along every coordinate, as program outputs Hf, dHf.
  virtual void full_inertia_derivatives(const BaseTwist& twist, std::vector<ProgramOutput>& outs,
                                        Bindings& bindings) = 0;
  // Free-floating inverse_dynamics when this formulation has its own.
  virtual bool free_floating_inverse_dynamics() = 0;

  // ---- Fused kernels: dynamics (H and h = C qd + forces) and nonlinear_effects (h alone) as one
  // program each, one trigonometric pass, when this formulation has them; false: the family
  // builds them from inertia_and_bias / bias and the force kernels.
  virtual bool dynamics() { return false; }
  virtual bool nonlinear_effects() { return false; }

  // ---- The inverse_dynamics_derivatives kernel (dtau/dq, dtau/dqd, every base) when this
  // formulation can differentiate its own inverse dynamics; false: none.
  virtual bool inverse_dynamics_derivatives() { return false; }
};

// Can the recursions describe this robot? (Rigid serial chain, fixed or free-floating base.)
bool recursions_apply(const SymbolicDynamics& d);
// The recursive formulation where it applies, else the Lagrangian one.
std::unique_ptr<Formulation> choose_formulation(KernelContext& context);
std::unique_ptr<Formulation> recursive_formulation(KernelContext& context);
std::unique_ptr<Formulation> lagrangian_formulation(KernelContext& context);

}  // namespace recoverdyn::codegen
