// The model the failure-recoverability analysis works on (paper 1, Sec. II): the coordinates of
// H(q) qdd + C qd = tau, the inertia matrix with the design symbols kept (to solve for design
// conditions) and with the symbols at their values (for the verdicts), and which coordinates are
// torque-free even before a failure (unactuated joints or base coordinates).
//
// Floating bases: the base translation is taken at the system CM, as in paper 1 Sec. II and its
// ref. [11] ("the translational DOF that correspond to the system CM"). With p the linear momentum,
// v_G = v_0 + B w / M (B the translation/rotation block of H, w the remaining rates) is an exact
// change of coordinates; it block-diagonalises H into M 1 and the Schur complement
// H_rr - B^T B / M, and it maps a failed thruster force on x0 to a zero generalised force on the
// system-CM translation x0 (virtual work F.dr_0 = F.dr_G - F.(B/M) dw), so failures keep their
// meaning. In the raw base-CM coordinates h_{x0,j} is nonzero, but only through the configuration
// dependent offset between the base CM and the conserved system CM.
#pragma once

#include "generator/description/robot_description.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace recoverdyn::analysis {

// An entry of H as numerator / denominator, both reduced modulo s^2 + c^2 - 1 (design symbols kept).
struct RationalEntry {
  GiNaC::ex numerator, denominator;
};

struct AnalysisModel {
  const RobotDescription* robot = nullptr;
  SymbolicDynamics dynamics;
  std::vector<Coordinate> coordinates;  // rows of H (floating: translation = system CM)
  GiNaC::matrix inertia_symbolic;       // H with every design symbol kept
  GiNaC::matrix inertia;                // H at the parameter values (defaults or --set)
  GiNaC::exmap values;                  // design symbol -> exact value
  std::vector<GiNaC::symbol> parameters;  // design symbols in declaration order
  bool system_cm_translation = false;   // floating base: translation rows re-based at the system CM
  std::vector<std::string> notes;       // modelling remarks shown in the reports
  // Canonical forms of the entries of inertia_symbolic (n x n), computed once when the model is
  // small enough; empty when there are no design symbols or the entries are too large.
  std::vector<std::vector<RationalEntry>> symbolic_canonical;

  int index_of(const std::string& name) const;  // -1 when unknown
  std::size_t dof() const { return coordinates.size(); }
};

// Builds the analysis model of an already loaded robot (overrides applied to its defaults).
// max_nodes: the largest symbolic entry (shared DAG nodes) that is canonicalised.
AnalysisModel build_analysis_model(const RobotDescription& robot, std::size_t max_nodes = 1500);

// Inputs of an ExpressionTape / torus test over these coordinates (c, s or q, then qd), plus
// the given extra symbols.
std::vector<GiNaC::symbol> coordinate_inputs(const std::vector<Coordinate>& coordinates,
                                             const std::vector<GiNaC::symbol>& extra = {});

}  // namespace recoverdyn::analysis
