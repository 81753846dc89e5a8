#include "generator/analysis/decoupling_figure.hpp"

#include "generator/symbolic/expression_tape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace recoverdyn {

using namespace GiNaC;

std::vector<SingularCurvePoint> singular_configurations(const SymbolicDynamics& d, const DecouplingAnalysis& dec,
                                                        int samples) {
  std::vector<SingularCurvePoint> out;
  if (!dec.a20_value) return out;
  const double a20 = *dec.a20_value, a21 = *dec.a21_value, a22 = *dec.a22_value;
  // End effector and system CM in the base frame, as functions of (c1, s1, c2, s2).
  const KinematicModel& kin = d.kinematics;
  ex cx = 0, cy = 0;
  for (std::size_t k = 0; k < kin.bodies.size(); ++k) {
    cx += kin.bodies[k].mass * kin.bodies[k].com(0, 0);
    cy += kin.bodies[k].mass * kin.bodies[k].com(1, 0);
  }
  for (const auto& r : kin.rotors) {
    cx += r.mass * r.com(0, 0);
    cy += r.mass * r.com(1, 0);
  }
  exmap values = d.robot->default_substitution();
  ex total = kin.total_mass;
  std::vector<ex> outputs = {(d.end_effector(0, 0) - cx / total).subs(values), (d.end_effector(1, 0) - cy / total).subs(values)};
  const Coordinate &q1 = kin.joints[0], &q2 = kin.joints[1];
  ExpressionTape tape({q1.c, q1.s, q2.c, q2.s}, outputs);
  auto add = [&](double angle1, double angle2) {
    std::vector<double> p = tape.evaluate({std::cos(angle1), std::sin(angle1), std::cos(angle2), std::sin(angle2)});
    out.push_back({angle1, angle2, p[0], p[1], std::hypot(p[0], p[1])});
  };
  // Sweep q1 too: (a20 c1 + a21) c2 - a20 s1 s2 = -a22, i.e. R cos(q2 + phi) = -a22, fills the
  // turning points that the q2 sweep misses.
  for (int i = 0; i <= samples; ++i) {
    double angle1 = -M_PI + 2 * M_PI * i / samples;
    double x = a20 * std::cos(angle1) + a21, y = a20 * std::sin(angle1), r = std::hypot(x, y);
    if (r == 0 || std::abs(a22 / r) > 1) continue;
    double phi = std::atan2(y, x);
    for (int branch : {-1, 1}) add(angle1, std::remainder(branch * std::acos(-a22 / r) - phi, 2 * M_PI));
  }
  for (int i = 0; i <= samples; ++i) {
    double angle2 = -M_PI + 2 * M_PI * i / samples;
    double rhs = -(a21 * std::cos(angle2) + a22) / a20;  // cos(q1 + q2) = rhs
    if (std::abs(rhs) > 1) continue;
    for (int branch : {-1, 1}) add(std::remainder(branch * std::acos(rhs) - angle2, 2 * M_PI), angle2);
  }
  return out;
}

std::vector<std::string> write_decoupling_figure(const SymbolicDynamics& d, const DecouplingAnalysis& dec,
                                                 const std::string& directory, const std::string& stem) {
  std::vector<SingularCurvePoint> points = singular_configurations(d, dec);
  if (points.empty()) return {};
  std::string data = directory + "/" + stem + ".dat", script = directory + "/" + stem + ".gp";
  {
    std::ofstream out(data);
    out << "# q1_deg q2_deg ee_x ee_y ee_radius  (det A = 0, paper 2 eq. 47; EE relative to the system CM, theta0 = 0)\n";
    for (const auto& p : points)
      out << p.q1 * 180 / M_PI << " " << p.q2 * 180 / M_PI << " " << p.ee_x << " " << p.ee_y << " " << p.ee_radius << "\n";
  }
  double rmin = points.front().ee_radius, rmax = rmin;
  for (const auto& p : points) {
    rmin = std::min(rmin, p.ee_radius);
    rmax = std::max(rmax, p.ee_radius);
  }
  std::vector<std::string> files = {data, script};
  for (const char* format : {"png", "svg"}) {
    std::string image = directory + "/" + stem + "." + format;
    std::string format_script = directory + "/" + stem + "_" + format + ".gp";
    std::ofstream gp(format_script);
    gp << (std::string(format) == "png" ? "set terminal pngcairo size 1200,560\n" : "set terminal svg size 1200,560\n");
    gp << "set output '" << image << "'\n";
    gp << "set multiplot layout 1,2 title 'det A(q) = 0: ^0D_2^* = a_{20} cos(q_1+q_2) + a_{21} cos q_2 + a_{22} = 0 (paper 2, eq. 47, Fig. 10)'\n";
    gp << "set title '(a) singular configurations'\nset xlabel 'q_1 (deg)'\nset ylabel 'q_2 (deg)'\nset grid\n";
    gp << "set xrange [-180:180]\nset yrange [-180:180]\n";
    gp << "plot '" << data << "' using 1:2 with points pt 7 ps 0.3 title 'det A = 0'\n";
    gp << "set title '(b) end-effector points (system CM at origin)'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\n";
    gp << "set xrange [*:*]\nset yrange [*:*]\nset parametric\nset trange [0:2*pi]\n";
    gp << "plot '" << data << "' using 3:4 with points pt 7 ps 0.3 title 'attitude 0', "
       << rmin << "*cos(t), " << rmin << "*sin(t) with lines dt 2 title 'workspace annulus (any attitude)', "
       << rmax << "*cos(t), " << rmax << "*sin(t) with lines dt 2 notitle\n";
    gp << "unset multiplot\n";
    gp.close();
    std::string command = "gnuplot '" + format_script + "' >/dev/null 2>&1";
    if (std::system(command.c_str()) == 0) files.push_back(image);
    files.push_back(format_script);
  }
  files.erase(std::remove(files.begin(), files.end(), script), files.end());
  return files;
}

}  // namespace recoverdyn
