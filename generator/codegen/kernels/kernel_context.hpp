// What every kernel builder shares for one robot: its symbolic dynamics and the inputs of the
// straight-line programs (sin/cos of the joint angles, positions, rates, design parameters),
// the kernels built so far, and the small helpers that turn expressions into kernels. The
// builders of each family (kernels/*.cpp) and both formulations work through it.
#pragma once

#include "generator/codegen/catalogue.hpp"
#include "generator/codegen/kernel_builders.hpp"
#include "generator/codegen/straight_line_program.hpp"
#include "generator/dynamics/spatial_recursions.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn::codegen {

class KernelContext {
 public:
  KernelContext(const SymbolicDynamics& d, const GenerateOptions& options);

  const SymbolicDynamics& d;
  const GenerateOptions options;
  const int n;  // dof
  bool has_gravity = false;
  RobotKernels result;
  RobotSizes sizes;

  // A public kernel's signature from the catalogue, with its documentation.
  KernelSpec spec(const std::string& name, const std::string& doc) const;
  KernelSpec pair_spec(const std::string& name, const FailurePair& pair, const std::string& doc) const;

  // Program inputs: trig, positions, (rates), parameters, then `extra`.
  std::vector<ProgramInput> inputs(bool with_rates, const std::vector<ProgramInput>& extra = {}) const;
  std::vector<ProgramInput> rate_and_parameter_inputs() const;
  // One sin/cos per joint angle, only for the ones the programs read.
  std::string trig_preamble(const std::vector<const StraightLineProgram*>& programs, OperationCount& count) const;
  // `k` with its body one straight-line program (phase 0 only) over `outs`, then `epilogue`.
  KernelSpec tape_kernel(KernelSpec k, bool with_rates, const std::vector<ProgramOutput>& outs,
                         const std::string& epilogue = "", const Bindings& bindings = {},
                         const std::vector<ProgramInput>& extra = {}) const;

  // Outputs of a symmetric matrix (upper triangle computed, both triangles written).
  static void symmetric_outputs(std::vector<ProgramOutput>& outs, const GiNaC::matrix& M, const std::string& array,
                                int phase = 0, int offset = 0);
  static void vector_outputs(std::vector<ProgramOutput>& outs, const std::vector<GiNaC::ex>& v,
                             const std::string& array, int phase = 0);
  static std::vector<GiNaC::ex> entries(const GiNaC::matrix& M);

  // Generalized forces besides inertia and bias: gravity, springs, dampers.
  bool has_extra_forces() const { return has_gravity || d.spring_force.has_value(); }
  // Code that adds them into `h` (dof) by calling their kernels.
  std::string add_extra_forces(const std::string& h, OperationCount& count) const;
  // A kernel or helper built before; std::logic_error if none.
  const KernelSpec& find(const std::string& name) const;

  std::vector<GiNaC::ex> rate_symbols() const;
  std::vector<GiNaC::ex> zeros() const { return std::vector<GiNaC::ex>(n, GiNaC::ex(0)); }
  // Acceleration symbols qdd0.. with their program inputs qdd[i].
  void acceleration_symbols(std::vector<ProgramInput>& inputs, std::vector<GiNaC::ex>& qdd) const;
  // Base twist placeholders nu_b0.. (with their program inputs nu[r]).
  std::vector<GiNaC::ex> base_twist_symbols(int base_dim, std::vector<ProgramInput>* inputs = nullptr) const;

 private:
  std::vector<ProgramInput> trig_, positions_, rates_, parameters_;
  std::vector<int> trig_index_;
};

// Arguments of the private helpers (the public kernels take theirs from the catalogue).
KernelArgument helper_in(const std::string& name, int rows, int cols = 1);
KernelArgument helper_out(const std::string& name, int rows, int cols = 1);
KernelArgument parameters_argument();

// Documentation of H in H qdd + C qd (+ g) = tau (paper 1 eq. 1).
inline constexpr const char* kInertiaDoc = "joint-space inertia H(q), symmetric";

}  // namespace recoverdyn::codegen
