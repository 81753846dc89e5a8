// Paper 2 Fig. 10: (a) the manipulator configurations where det A(q) = 0 (0D2* = 0, eq. 47) and
// (b) the workspace points the end effector reaches in them, as data files plus a gnuplot script
// that renders PNG and SVG.
#pragma once

#include "generator/analysis/decoupling_matrix.hpp"

#include <string>
#include <vector>

namespace recoverdyn {

struct SingularCurvePoint {
  double q1, q2;        // rad
  double ee_x, ee_y;    // end effector relative to the system CM, spacecraft attitude 0 (m)
  double ee_radius;     // distance from the system CM (independent of the attitude)
};

// Samples the curve a20 cos(q1+q2) + a21 cos q2 + a22 = 0 (planar two-link free-floating).
std::vector<SingularCurvePoint> singular_configurations(const SymbolicDynamics& dynamics,
                                                        const DecouplingAnalysis& decoupling, int samples = 720);

// Writes DIR/<stem>.dat and DIR/<stem>.gp and runs gnuplot (when installed) to make
// DIR/<stem>.png and DIR/<stem>.svg. Returns the files written.
std::vector<std::string> write_decoupling_figure(const SymbolicDynamics& dynamics, const DecouplingAnalysis& decoupling,
                                                 const std::string& directory, const std::string& stem);

}  // namespace recoverdyn
