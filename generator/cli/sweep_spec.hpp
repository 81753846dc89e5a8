// A sweep specification (docs/sweep_format.md): a scenario template and what varies over the
// cases - design parameters of the robot, the failed joints, initial values and controller
// entries - combined as a Cartesian product or zipped. Every case has a stable index; its inputs
// are a pure function of that index (random draws come from a seed derived from the draw index),
// so a case's result never depends on how the sweep was split over threads or ranks.
#pragma once

#include "support/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace recoverdyn::cli {

class SweepTemplate;

// A sweep file the command cannot run: "file:line: field: reason", exit status 2.
struct SweepSpecError : InputError {
  using InputError::InputError;
};

// One value of a swept input: the double the scenario gets and, for design parameters, the exact
// decimal or rational text the verdict is evaluated at ("1/20" for the second of 11 points from 0
// to 0.5; the shortest round-trip decimal of a random draw).
struct SweptValue {
  double value = 0;
  std::string exact;
};

struct SweptInput {
  enum class Kind { parameter, initial, controller };
  Kind kind = Kind::parameter;
  std::string key;     // l2 | q1_deg | set_points.q1_deg, terms[0].kp (path inside controller:)
  std::string column;  // its CSV column
  int line = 0;        // in the sweep file
  // A grid or list (values), or a random range drawn once per draw index.
  std::vector<SweptValue> values;
  bool random = false;
  double low = 0, high = 0;
};

struct SweepSpec {
  std::string file;             // the sweep file
  std::string name;             // `sweep:`, default: the file's stem
  YAML::Node scenario;          // the template (a scenario mapping)
  std::string scenario_file;    // where the template's relative paths resolve
  std::shared_ptr<const SweepTemplate> scenario_template;  // its robot and kernels
  std::vector<SweptInput> inputs;  // in file order, random inputs last
  // Failure sets (coordinate names); empty: the template's failed_joints.
  std::vector<std::vector<std::string>> failed;
  bool failed_swept = false;
  int failed_line = 0;
  bool zip = false;
  std::size_t draws = 0;        // random draws (0: no random inputs)
  std::uint64_t seed = 1;
  std::size_t max_cases = 100000;
  int max_cases_line = 0;
  std::vector<std::string> metrics;  // chosen metrics, in output order
  double tolerance = 1.0 * 3.14159265358979323846 / 180.0;  // reached / settle_time, rad
  double rate_tolerance = 1e-3;                              // drift_free, rad/s
};

// Reads and validates a sweep file against its template's robot (design parameter names, joint
// names, initial keys, controller paths). max_cases_override (--max-cases; 0: none) replaces
// the file's max_cases. Throws SweepSpecError.
SweepSpec read_sweep_spec(const std::string& path, std::size_t max_cases_override = 0);

// Every metric the sweep can report, in the default output order.
const std::vector<std::string>& all_sweep_metrics();

// The inputs of one case.
struct CaseInputs {
  std::size_t index = 0;
  std::uint64_t seed = 0;         // derived from the index (recorded; stable under any split)
  std::vector<SweptValue> values;  // one per SweepSpec::inputs
  std::vector<std::string> failed;  // the failure set
};

std::size_t case_count(const SweepSpec& spec);
CaseInputs case_inputs(const SweepSpec& spec, std::size_t index);

// splitmix64: the seed of a case or a draw from the sweep seed and an index.
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t index);
// Shortest decimal that reads back as `v` (the CSV's and the emitted scenarios' number format).
std::string number_text(double v);

}  // namespace recoverdyn::cli
