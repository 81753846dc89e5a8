// The scenario template of a sweep: the scenario mapping with its robot resolved to an absolute
// path, the robot's kernels (built in, or compiled into the robot cache once), and each case's
// scenario text - the template with the case's inputs written in. A case is run by reading that
// text with the scenario reader (runtime/scenario), exactly as `recoverdyn simulate` reads a file,
// so a case and the same scenario simulated alone give the same numbers.
#pragma once

#include "generator/cli/sweep_spec.hpp"
#include "runtime/model/robot_model.hpp"
#include "runtime/scenario/scenario.hpp"
#include "support/yaml/field_reader.hpp"

#include <memory>
#include <string>
#include <vector>

namespace recoverdyn::compile {
class RobotCache;
}

namespace recoverdyn::cli {

class SweepTemplate {
 public:
  SweepTemplate();
  ~SweepTemplate();
  SweepTemplate(SweepTemplate&&) noexcept;
  SweepTemplate& operator=(SweepTemplate&&) noexcept;

  // Reading the spec: resolves the template's robot (relative to spec.scenario_file), loads its
  // kernels and reads the template once as a scenario; `where` is the spec's scenario: node.
  void load(SweepSpec& spec, const YAML::Node& where, const yaml::FieldReader& reader);
  // Checks a swept input against the robot / the template (its error at `node`).
  void check_input(const SweptInput& in, const std::string& field, const YAML::Node& node,
                   const yaml::FieldReader& reader) const;
  // Reads case 0's scenario; an error there is reported at the spec's scenario: line.
  void validate_first_case(const SweepSpec& spec, const yaml::FieldReader& reader) const;

  const std::string& robot_name() const { return robot_name_; }
  const std::string& robot_file() const { return robot_file_; }
  // Coordinates that can fail (not the base's).
  std::vector<std::string> joints() const;
  const runtime::KernelTable& kernels() const { return *kernels_; }

  // The case's scenario as YAML text (robot path absolute) and read as a scenario.
  static std::string case_scenario_text(const SweepSpec& spec, const CaseInputs& inputs);
  runtime::Scenario case_scenario(const SweepSpec& spec, const CaseInputs& inputs) const;
  runtime::KernelLookup lookup() const;

 private:
  std::unique_ptr<compile::RobotCache> cache_;
  const runtime::KernelTable* kernels_ = nullptr;
  std::unique_ptr<runtime::RobotModel> model_;
  std::string robot_name_, robot_file_;
  int scenario_line_ = 0;
};

}  // namespace recoverdyn::cli
