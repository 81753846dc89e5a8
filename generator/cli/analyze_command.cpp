// recoverdyn analyze ROBOT.yaml [--failed NAME[,NAME...]] [--json | --markdown] [--set name=value]:
// the exact failure-recoverability analysis of paper 1 (generator/analysis).
#include "generator/analysis/report.hpp"
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"

#include <iostream>
#include <memory>
#include <sstream>

namespace recoverdyn::cli {

namespace {

struct AnalyzeOptions {
  std::string robot;
  std::vector<std::string> failed;  // each occurrence: one failure set "q1" or "q1,q2"
  bool json = false;
  bool markdown = false;
  std::vector<std::string> set;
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
  analysis::AnalysisReport report = analysis::analyze_failures(robot, sets);
  std::cout << (o.json ? analysis::render_json(report)
                       : o.markdown ? analysis::render_markdown(report) : analysis::render_text(report));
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
  sub->callback([o, &run] { run = [o] { return run_analyze(*o); }; });
}

}  // namespace recoverdyn::cli
