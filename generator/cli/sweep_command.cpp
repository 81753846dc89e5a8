// recoverdyn sweep SPEC.yaml -o OUT/ [--threads N] [--resume] [--max-cases N]
// [--write-scenarios DIR] [-q]: every case of a sweep (docs/sweep_format.md) on all cores, or
// over the ranks of an MPI job (mpirun -n K recoverdyn sweep ...), into OUT/cases.csv and
// OUT/summary.json. A bad spec is "file:line: field: reason", exit status 2; a case that fails
// is a row saying why, never the end of the sweep.
#include "generator/cli/sweep_command.hpp"

#include "generator/cli/sweep_case.hpp"
#include "generator/cli/sweep_distributed.hpp"
#include "generator/cli/sweep_output.hpp"
#include "generator/cli/sweep_pool.hpp"
#include "generator/cli/sweep_template.hpp"
#include "generator/description/exact_number.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace recoverdyn::cli {

namespace {

struct SweepOptions {
  std::string spec;
  std::string output;
  unsigned threads = 0;
  bool resume = false;
  std::size_t max_cases = 0;
  std::string write_scenarios;
  bool quiet = false;
};

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The template's own parameters: (not swept) at their exact text, for the verdicts.
std::map<std::string, std::string> fixed_parameters(const SweepSpec& spec) {
  std::map<std::string, std::string> out;
  const YAML::Node p = spec.scenario["parameters"];
  if (!p.IsDefined() || !p.IsMap()) return out;
  for (const auto& kv : p) {
    if (!kv.first.IsScalar() || !kv.second.IsScalar()) continue;
    const std::string text = kv.second.Scalar();
    out[kv.first.Scalar()] = parse_exact_number(text) ? text : number_text(std::stod(text));
  }
  return out;
}

void write_case_scenarios(const SweepSpec& spec, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UsageError("sweep --write-scenarios " + dir + ": cannot create the folder");
  const std::size_t n = case_count(spec);
  for (std::size_t k = 0; k < n; ++k)
    write_file_atomically((std::filesystem::path(dir) / fmt::format("case_{:06d}.yaml", k)).string(),
                          SweepTemplate::case_scenario_text(spec, case_inputs(spec, k)));
}

void run_local_sweep(const SweepSpec& spec, ExactVerdicts& verdicts, const SweepJob& job) {
  SweepOutput out(job.out_dir, job.header, case_count(spec), job.identity, job.resume);
  std::atomic<std::size_t> next{out.next()};
  const std::size_t total = out.total();
  SweepProgress progress(total, out.next(), job.quiet);
  auto take = [&]() -> std::size_t {
    const std::size_t k = next.fetch_add(1);
    return k < total ? k : std::numeric_limits<std::size_t>::max();
  };
  run_case_pool(spec, verdicts, job.threads, take, [&](std::size_t index, std::string row) {
    out.add(index, std::move(row));
    progress.update(out.next());
  });
  progress.finish(out.next());
  out.finish();
}

int run_sweep(const SweepOptions& o) {
  if (o.output.empty()) throw UsageError("sweep: -o OUT/ is required");
  SweepSpec spec = read_sweep_spec(o.spec, o.max_cases);
  if (!o.write_scenarios.empty()) write_case_scenarios(spec, o.write_scenarios);
  ExactVerdicts verdicts(spec.scenario_template->robot_file(), fixed_parameters(spec));
  SweepJob job;
  job.out_dir = o.output;
  job.header = sweep_header(spec);
  job.resume = o.resume;
  job.quiet = o.quiet;
  YAML::Emitter emitted;
  emitted << spec.scenario;
  job.identity = fingerprint(file_text(o.spec) + "\n" + emitted.c_str() + "\n" + job.header +
                             std::to_string(case_count(spec)));
  const bool distributed = distributed_launch();
  // One rank per core is the usual MPI layout: each rank then runs one thread unless told.
  job.threads = o.threads ? o.threads : distributed ? 1 : default_thread_count();
  bool writer = true;
  if (distributed) writer = run_distributed_sweep(spec, verdicts, job);
  else run_local_sweep(spec, verdicts, job);
  if (!writer) return 0;
  write_sweep_summary(o.output, spec.name, spec.inputs.size());
  if (!o.quiet) {
    nlohmann::json summary = nlohmann::json::parse(file_text((std::filesystem::path(o.output) / "summary.json").string()));
    std::string verdict_counts;
    for (const auto& [v, n] : summary["verdicts"].items()) verdict_counts += fmt::format("{}{} {}", verdict_counts.empty() ? "" : ", ", n.get<std::size_t>(), v);
    std::cout << fmt::format("{}: {} cases ({}) -> {}/cases.csv, {}/summary.json\n", spec.name,
                             summary["cases"].get<std::size_t>(), verdict_counts, o.output, o.output);
  }
  return 0;
}

}  // namespace

void register_sweep(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", std::string("Run every case of a sweep (docs/sweep_format.md) into OUT/cases.csv") +
                   (mpi_built() ? " (built with MPI: mpirun -n K distributes the cases over K ranks)" : ""));
  cmd->add_option("spec", o->spec, "sweep file (robots/sweeps/*.yaml)")->required();
  cmd->add_option("-o,--output", o->output, "output folder (cases.csv, summary.json)")->required();
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores; under MPI: 1 per rank)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o->resume, "continue a stopped sweep from OUT/cases.csv.partial");
  cmd->add_option("--max-cases", o->max_cases, "allow up to this many cases (replaces the file's max_cases)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--write-scenarios", o->write_scenarios, "also write each case's scenario to DIR/case_NNNNNN.yaml");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress or summary line");
  cmd->callback([o, &run] { run = [o] { return run_sweep(*o); }; });
}

}  // namespace recoverdyn::cli
