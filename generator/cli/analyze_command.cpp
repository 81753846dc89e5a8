// recoverdyn analyze ROBOT.yaml [--failed NAME[,NAME...]] [--json | --markdown] [--set name=value]
// [--max-work N]: the exact failure-recoverability analysis of paper 1 (generator/analysis).
// Progress goes to stderr once it runs a few seconds; a model over the size guard stops with
// exit status 2, naming its size and --max-work.
#include "generator/analysis/decoupling_figure.hpp"
#include "generator/analysis/decoupling_matrix.hpp"
#include "generator/analysis/report.hpp"
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/symbolic/expression_printer.hpp"
#include "generator/symbolic/trig_canonical.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace recoverdyn::cli {

namespace {

struct AnalyzeOptions {
  std::string robot;
  std::vector<std::string> failed;  // each occurrence: one failure set "q1" or "q1,q2"
  bool json = false;
  std::string figures;
  bool markdown = false;
  std::vector<std::string> set;
  std::size_t max_work = analysis::kDefaultMaxAnalysisWork;
};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw UsageError("--failed: empty coordinate name in '" + text + "'");
    out.push_back(item.substr(b, e - b + 1));
  }
  if (out.empty()) throw UsageError("--failed: no coordinate named");
  return out;
}

int run_analyze(const AnalyzeOptions& o) {
  if (o.json && o.markdown) throw UsageError("analyze: choose one of --json and --markdown");
  RobotDescription robot = read_robot_description(o.robot);
  apply_overrides(robot, parse_overrides(o.set));
  std::vector<std::vector<std::string>> sets;
  for (const auto& f : o.failed) sets.push_back(split_names(f));
  analysis::AnalysisLimits limits;
  limits.max_work = o.max_work;
  analysis::AnalysisReport report = analysis::analyze_failures(robot, sets, limits);
  std::string rendered = o.json ? analysis::render_json(report)
                                : o.markdown ? analysis::render_markdown(report) : analysis::render_text(report);
  if (!robot.flexible()) {
    std::cout << rendered;
    return 0;
  }
  // Flexible joints (paper 2): structure of H_q,theta_m and the decoupling matrix A(q) (44a, 47).
  SymbolicDynamics dynamics = derive_dynamics(robot);
  DecouplingAnalysis dec = analyze_decoupling(dynamics);
  TrigCanonicalizer canon(dynamics.coordinates);
  auto text = [&](const GiNaC::ex& e) { return to_text(canon.to_trig_functions(e)); };
  std::string singular = dec.a20 ? "a20*cos(q1+q2) + a21*cos(q2) + a22 = 0 with a20 = " + to_text(*dec.a20) +
                                       ", a21 = " + to_text(*dec.a21) + ", a22 = " + to_text(*dec.a22)
                                 : dec.singular_set;
  std::vector<std::string> figures;
  if (!o.figures.empty()) figures = write_decoupling_figure(dynamics, dec, o.figures, robot.name + "_decoupling");
  if (o.json) {
    nlohmann::json j = nlohmann::json::parse(rendered);
    nlohmann::json d;
    // det A = (-1)^N det H_q,theta_m / (det S det H_theta_m,theta_m); S and H_theta_m,theta_m are
    // positive definite, so only the coupling determinant decides where A is singular.
    const std::size_t joints = robot.links.size();
    d["determinant"] = std::string(joints % 2 ? "-" : "") + "(" + text(dec.determinant) + ")/(det(S)*det(H_theta_m_theta_m))";
    d["coupling_determinant"] = text(dec.determinant);
    d["determinant_method"] = dec.determinant_method;
    d["singular_set"] = dec.a20 ? "a20*cos(q1+q2)+a21*cos(q2)+a22 = 0" : dec.singular_set;
    d["singular_factors"] = nlohmann::json::array();
    for (const auto& f : dec.singular_factors) d["singular_factors"].push_back(text(f) + " = 0");
    if (dec.a20) {
      d["a20"] = *dec.a20_value;
      d["a21"] = *dec.a21_value;
      d["a22"] = *dec.a22_value;
      d["a20_exact"] = to_text(*dec.a20);
      d["a21_exact"] = to_text(*dec.a21);
      d["a22_exact"] = to_text(*dec.a22);
    }
    d["coupling_strictly_upper_triangular"] = dec.structure.coupling_strictly_upper_triangular;
    d["triangularity_method"] = dec.structure.triangularity_method;
    d["equations"] = {"(31a)/(31b) structure of H_q,theta_m", "(44a), (44c) A = -S^-1 H_q,theta_m H_theta_m,theta_m^-1",
                      "(47) det A = 0 <=> 0D2* = 0"};
    if (!figures.empty()) d["figures"] = figures;
    j["decoupling"] = d;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::ostringstream extra;
  const char* h = o.markdown ? "\n## Flexible joints (paper 2)\n\n" : "\nFlexible joints (paper 2)\n";
  extra << h;
  extra << "  H_q,theta_m strictly upper triangular (eq. 31a): " << (dec.structure.coupling_strictly_upper_triangular ? "yes" : "no (eq. 31b)")
        << " [" << dec.structure.triangularity_method << "]\n";
  extra << "  det A(q) (A = -S^-1 H_q,theta_m H_theta_m,theta_m^-1, eqs. 44a, 44c): det H_q,theta_m = " << text(dec.determinant) << "\n"
        << "    [" << dec.determinant_method << "]\n";
  extra << "  static feedback linearization (45) is singular where (eq. 47): " << singular << "\n";
  if (dec.a20)
    extra << fmt::format("    numerically a20* = {:.6g}, a21* = {:.6g}, a22* = {:.6g}\n", *dec.a20_value, *dec.a21_value, *dec.a22_value);
  for (const auto& f : figures) extra << "  figure: " << f << "\n";
  std::cout << rendered << extra.str();
  return 0;
}

}  // namespace

void register_analyze(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* sub = app.add_subcommand("analyze", "Decide exactly which joint failures are recoverable (paper 1)");
  sub->add_option("robot", o->robot, "robot description (YAML)")->required();
  sub->add_option("--failed", o->failed,
                  "failed coordinates NAME[,NAME...] (one failure; repeat for several); default: each joint alone");
  sub->add_flag("--json", o->json, "print one JSON object (schema recoverdyn.analyze/1)");
  sub->add_flag("--markdown", o->markdown, "print Markdown with LaTeX formulas");
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->add_option("--max-work", o->max_work,
                  "size guard: the largest analysis run, operations of H times coordinates (0: no limit)")
      ->default_val(analysis::kDefaultMaxAnalysisWork);
  sub->add_option("--figures", o->figures, "flexible joints: write the det A = 0 figure (paper 2 Fig. 10) into this folder");
  sub->callback([o, &run] { run = [o] { return run_analyze(*o); }; });
}

}  // namespace recoverdyn::cli
