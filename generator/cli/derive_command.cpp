// recoverdyn derive ROBOT.yaml [--latex] [--json]: the symbolic model in readable form.
#include "generator/analysis/exact_zero.hpp"
#include "generator/analysis/modular_torus.hpp"
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/expression_tape.hpp"
#include "generator/symbolic/torus_identity.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <array>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace recoverdyn::cli {

namespace {

struct DeriveOptions {
  std::string robot;
  bool latex = false;
  bool json = false;
  std::vector<std::string> set;
  std::size_t max_nodes = 0;  // 0: automatic (planar 400, spatial 150)
};

// Entries are shown in canonical form (polynomials in c_j, s_j over the design symbols) where
// that is cheap: small polynomials keep their symbols; larger or rational entries (momentum-
// reduced models) are shown with the parameters at their values; the largest only by size
// (`recoverdyn generate` turns them into code). Zero tests use exact torus evaluation (mod p).
class Presenter {
 public:
  Presenter(const SymbolicDynamics& d, std::size_t max_nodes, bool latex)
      : canon_(d.coordinates), coordinates_(d.coordinates), values_(d.robot->default_substitution()),
        max_nodes_(max_nodes), latex_(latex) {
    for (const auto& c : d.coordinates) {
      if (c.trigonometric()) {
        inputs_.push_back(c.c);
        inputs_.push_back(c.s);
      }
      inputs_.push_back(c.q);
      inputs_.push_back(c.qd);
    }
    parameters_ = d.parameter_symbols();
    for (const auto& s : parameters_) inputs_.push_back(s);
  }
  std::string show(const GiNaC::ex& e) const {
    ExpressionTape tape(inputs_, {e});
    std::size_t nodes = tape.node_count();  // not size(): that depends on GiNaC's sign choices
    bool rational = false;
    for (const auto& op : tape.ops()) rational = rational || (op.kind == TapeOp::Kind::pow && op.exponent < 0);
    // A rational entry through many angles (the momentum-reduced H* of a tree) costs polynomial
    // gcds that grow steeply with the angles: the analysis' limit (exact_zero.hpp) applies here.
    if (rational && analysis::expression_facts(e, coordinates_, parameters_).angles > analysis::kMaxAnglesRational)
      return fmt::format("<{} shared subexpressions, rational in more than {} angles; see `recoverdyn generate`>", nodes,
                         analysis::kMaxAnglesRational);
    if (!rational && nodes <= max_nodes_ / 2) return print(canon_.canonical(e));
    if (nodes <= (rational ? max_nodes_ / 2 : max_nodes_))
      return print(canon_.canonical(e.subs(values_))) + (parameters_.empty() ? "" : "   [parameters at their values]");
    return fmt::format("<{} shared subexpressions; see `recoverdyn generate`>", nodes);
  }
  // Which expressions are not identically zero (exact torus evaluation, symbols sampled too).
  // Modular evaluation keeps numbers small on deep chains; rational evaluation is the fallback
  // for constants that have no image mod p (irrational rotation entries).
  std::vector<bool> nonzero(const std::vector<GiNaC::ex>& es) const {
    if (auto r = analysis::modular_torus_test(es, coordinates_, parameters_, 8)) return r->nonzero;
    return torus_identity_test(es, coordinates_, parameters_).nonzero;
  }

 private:
  std::string print(const GiNaC::ex& e) const { return latex_ ? to_latex(e) : to_text(e); }
  TrigCanonicalizer canon_;
  std::vector<Coordinate> coordinates_;
  GiNaC::exmap values_;
  std::vector<GiNaC::symbol> inputs_, parameters_;
  std::size_t max_nodes_;
  bool latex_;
};

// The tree's structure for the report: each joint's parent and branch, and the entries of H
// that vanish because neither joint supports the other (Featherstone's CRBA sparsity). A base
// whose motion is eliminated (free-floating, attitude-controlled) couples every branch, so
// then no entry is structurally zero.
struct TreeStructure {
  std::vector<std::string> parent;   // per link: parent joint name or "base"
  std::vector<std::pair<std::string, std::vector<std::string>>> branches;  // first link, joints
  std::vector<std::pair<unsigned, unsigned>> zeros;  // (i, k), i < k, rows of H
  bool coupled_by_base = false;
};

TreeStructure tree_structure(const RobotDescription& robot, const SymbolicDynamics& d) {
  TreeStructure t;
  const KinematicModel& kin = d.kinematics;
  const std::size_t links = kin.joints.size();
  for (std::size_t k = 0; k < links; ++k) {
    t.parent.push_back(kin.parents[k] < 0 ? "base" : kin.joints[static_cast<std::size_t>(kin.parents[k])].name);
    if (kin.parents[k] < 0) t.branches.push_back({robot.links[k].name, {}});
    for (auto& [name, joints] : t.branches)
      if (name == robot.links[kin.branch_root(k)].name) joints.push_back(kin.joints[k].name);
  }
  t.coupled_by_base = d.free_floating.has_value() || d.attitude_controlled.has_value();
  const std::vector<int> lambda = inertia_tree(d);
  auto ancestor = [&](int a, int b) {  // is row a on row b's path to the root?
    for (int r = b; r >= 0; r = lambda[static_cast<std::size_t>(r)])
      if (r == a) return true;
    return false;
  };
  for (unsigned i = 0; i < lambda.size(); ++i)
    for (unsigned k = i + 1; k < lambda.size(); ++k)
      if (!ancestor(static_cast<int>(i), static_cast<int>(k))) t.zeros.push_back({i, k});
  return t;
}

int run_derive(const DeriveOptions& o) {
  RobotDescription robot = read_robot_description(o.robot);
  apply_overrides(robot, parse_overrides(o.set));
  SymbolicDynamics d = derive_dynamics(robot);
  // Spatial chains expand much more per node than planar ones: keep derive interactive.
  std::size_t max_nodes = o.max_nodes ? o.max_nodes : (robot.geometry == Geometry::planar ? 400 : 150);
  Presenter p(d, max_nodes, o.latex);
  const unsigned n = static_cast<unsigned>(d.dof());
  auto show = [&](const GiNaC::ex& e) { return p.show(e); };
  // Nonzero Christoffel symbols c_ijk (j <= k), decided once for all of them.
  std::vector<std::array<unsigned, 3>> index;
  std::vector<GiNaC::ex> symbols;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned a = 0; a < n; ++a)
      for (unsigned b = a; b < n; ++b) {
        index.push_back({i, a, b});
        symbols.push_back(d.velocity.christoffel[i][a][b]);
      }
  std::vector<bool> christoffel_nonzero = p.nonzero(symbols);
  std::string coordinate_list;
  for (const auto& c : d.coordinates) coordinate_list += (coordinate_list.empty() ? "" : ", ") + c.name;
  const TreeStructure tree = tree_structure(robot, d);
  for (auto [i, k] : tree.zeros)
    if (!d.inertia(i, k).is_zero())
      throw std::logic_error("derive: h_" + d.coordinates[i].name + d.coordinates[k].name + " is not an exact zero");

  if (o.json) {
    nlohmann::json j;
    j["robot"] = robot.name;
    j["base_mode"] = to_string(robot.base.mode);
    j["coordinates"] = nlohmann::json::array();
    for (const auto& c : d.coordinates) j["coordinates"].push_back(c.name);
    j["notation"] = "cN = cos(qN), sN = sin(qN); qNd = dq_N/dt";
    j["H"] = nlohmann::json::array();
    for (unsigned i = 0; i < n; ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (unsigned k = 0; k < n; ++k) row.push_back(show(d.inertia(i, k)));
      j["H"].push_back(row);
    }
    j["christoffel"] = nlohmann::json::array();
    for (std::size_t m = 0; m < index.size(); ++m) {
      if (!christoffel_nonzero[m]) continue;
      auto [i, a, b] = index[m];
      j["christoffel"].push_back({{"i", d.coordinates[i].name}, {"j", d.coordinates[a].name},
                                  {"k", d.coordinates[b].name}, {"expr", show(symbols[m])}});
    }
    j["christoffel_zero_test"] = "exact evaluation at 8 random torus points (mod 2^61-1; Schwartz-Zippel)";
    if (d.free_floating) {
      auto map_json = [&](const GiNaC::matrix& m) {
        nlohmann::json a = nlohmann::json::array();
        for (unsigned r = 0; r < m.rows(); ++r) {
          nlohmann::json row = nlohmann::json::array();
          for (unsigned k = 0; k < m.cols(); ++k) row.push_back(show(m(r, k)));
          a.push_back(row);
        }
        return a;
      };
      j["base_angular_velocity_map"] = map_json(d.free_floating->base_angular_map);
      j["base_linear_velocity_map"] = map_json(d.free_floating->base_linear_map);
    }
    if (robot.is_tree()) {
      nlohmann::json t;
      t["parents"] = tree.parent;
      t["branches"] = nlohmann::json::array();
      for (const auto& [name, joints] : tree.branches) t["branches"].push_back({{"first_link", name}, {"joints", joints}});
      t["H_zero_by_structure"] = nlohmann::json::array();
      for (auto [i, k] : tree.zeros) t["H_zero_by_structure"].push_back({d.coordinates[i].name, d.coordinates[k].name});
      t["branches_coupled_by_base"] = tree.coupled_by_base;
      j["tree"] = t;
    }
    if (d.gravity) {
      j["gravity"] = nlohmann::json::array();
      for (unsigned i = 0; i < n; ++i) j["gravity"].push_back(show((*d.gravity)(i, 0)));
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }

  const char* eq = " = ";
  std::cout << fmt::format("robot {} ({} base, {} geometry): coordinates {}\n", robot.name, to_string(robot.base.mode),
                           robot.geometry == Geometry::planar ? "planar" : "spatial", coordinate_list);
  std::cout << "notation: cN = cos(qN), sN = sin(qN), qNd = time derivative of qN\n\n";
  if (robot.is_tree()) {
    std::cout << "Kinematic tree (parent of each joint, Featherstone's lambda):";
    for (std::size_t k = 0; k < tree.parent.size(); ++k)
      std::cout << fmt::format("{} {} <- {}", k ? "," : "", d.kinematics.joints[k].name, tree.parent[k]);
    std::cout << "\n  branches on the base:";
    for (const auto& [name, joints] : tree.branches) std::cout << fmt::format(" {} ({})", name, fmt::join(joints, ", "));
    if (tree.coupled_by_base)
      std::cout << "\n  H is dense: the eliminated base motion couples every branch (zero momentum, eqs. A2-A4)\n\n";
    else
      std::cout << fmt::format("\n  H sparsity: {} of {} entries above the diagonal vanish by the tree (neither joint moves the "
                               "other's body; exact zeros)\n\n",
                               tree.zeros.size(), d.dof() * (d.dof() - 1) / 2);
  }
  if (d.free_floating) {
    // The reduction in the paper's A2 form: small polynomials, then the rational H*.
    const auto& ff = *d.free_floating;
    std::cout << "Momentum reduction (zero momentum, system CM fixed; paper 1 eq. A2 form):\n";
    std::cout << "  angular momentum about the system CM = D w0 + W qd, with\n";
    for (unsigned r = 0; r < ff.locked_inertia.rows(); ++r)
      for (unsigned k = 0; k < ff.locked_inertia.cols(); ++k)
        std::cout << fmt::format("  D_{}{}{}{}\n", r, k, eq, show(ff.locked_inertia(r, k)));
    for (unsigned r = 0; r < ff.angular_momentum_map.rows(); ++r)
      for (unsigned k = 0; k < n; ++k)
        std::cout << fmt::format("  W_{},{}{}{}\n", r, d.coordinates[k].name, eq, show(ff.angular_momentum_map(r, k)));
    std::cout << "  joint inertia after the linear momentum, J = H_qq - H_vq^T H_vq / M:\n";
    for (unsigned i = 0; i < n; ++i)
      for (unsigned k = i; k < n; ++k)
        std::cout << fmt::format("  J_{}{}{}{}\n", d.coordinates[i].name, d.coordinates[k].name, eq, show(ff.joint_inertia_cm(i, k)));
    std::cout << "  H = J - W^T D^-1 W\n\n";
  }
  std::cout << "Inertia matrix H(q) (paper 1 eq. 1" << (d.free_floating ? ", momentum-reduced as in eqs. A2-A4" : "")
            << "):\n";
  for (unsigned i = 0; i < n; ++i)
    for (unsigned k = i; k < n; ++k)
      std::cout << fmt::format("  h_{}{}{}{}\n", d.coordinates[i].name, d.coordinates[k].name, eq, show(d.inertia(i, k)));
  std::cout << "\nChristoffel symbols c_ijk = 1/2 (dh_ij/dq_k + dh_ik/dq_j - dh_jk/dq_i), nonzero ones (j <= k):\n";
  for (std::size_t m = 0; m < index.size(); ++m) {
    if (!christoffel_nonzero[m]) continue;
    auto [i, a, b] = index[m];
    std::cout << fmt::format("  c_{},{},{}{}{}\n", d.coordinates[i].name, d.coordinates[a].name, d.coordinates[b].name,
                             eq, show(symbols[m]));
  }
  if (d.free_floating) {
    const auto& ff = *d.free_floating;
    std::cout << "\nBase velocity from momentum conservation (zero momentum, base frame):\n";
    const char* wn[] = {"wx0", "wy0", "wz0"};
    const char* vn[] = {"vx0", "vy0", "vz0"};
    for (unsigned r = 0; r < ff.base_angular_map.rows(); ++r) {
      GiNaC::ex w = 0;
      for (unsigned k = 0; k < n; ++k) w += ff.base_angular_map(r, k) * d.coordinates[k].qd;
      std::cout << fmt::format("  {}{}{}\n", ff.base_angular_map.rows() == 1 ? "theta0d" : wn[r], eq, show(w));
    }
    for (unsigned r = 0; r < ff.base_linear_map.rows(); ++r) {
      GiNaC::ex v = 0;
      for (unsigned k = 0; k < n; ++k) v += ff.base_linear_map(r, k) * d.coordinates[k].qd;
      std::cout << fmt::format("  {}{}{}\n", vn[r], eq, show(v));
    }
  }
  if (d.gravity) {
    std::cout << "\nGravity vector g(q) = dV/dq:\n";
    for (unsigned i = 0; i < n; ++i) std::cout << fmt::format("  g_{}{}{}\n", d.coordinates[i].name, eq, show((*d.gravity)(i, 0)));
  }
  return 0;
}

}  // namespace

void register_derive(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<DeriveOptions>();
  CLI::App* sub = app.add_subcommand("derive", "Derive H(q), Christoffel symbols and the base-velocity map symbolically");
  sub->add_option("robot", o->robot, "robot description (YAML)")->required();
  sub->add_flag("--latex", o->latex, "print expressions in LaTeX");
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->add_option("--max-nodes", o->max_nodes, "largest expression (shared nodes) shown in canonical form");
  sub->callback([o, &run] { run = [o] { return run_derive(*o); }; });
}

}  // namespace recoverdyn::cli
