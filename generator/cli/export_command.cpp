// recoverdyn export ROBOT --urdf OUT.urdf [--set name=value]: the description as a URDF, plus
// OUT.overlay.yaml when the URDF cannot hold everything (base mode, gravity, design symbols,
// motors, failed joints). `recoverdyn import OUT.urdf --overlay OUT.overlay.yaml` (or reading
// the overlay directly) gives the same model back (generator/description/urdf_writer.hpp).
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/urdf_writer.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace recoverdyn::cli {

namespace {

struct ExportOptions {
  std::string robot;
  std::string urdf;
  std::vector<std::string> set;
  bool quiet = false;
};

int run_export(const ExportOptions& o) {
  if (o.urdf.empty()) throw UsageError("export: --urdf OUT.urdf is required");
  RobotDescription robot = read_robot_description(o.robot);
  apply_overrides(robot, parse_overrides(o.set));
  namespace fs = std::filesystem;
  fs::path urdf_path(o.urdf);
  UrdfExport out = export_urdf(robot, urdf_path.filename().string());
  fs::path overlay_path = urdf_path;
  overlay_path.replace_extension(".overlay.yaml");
  std::vector<std::pair<std::string, std::string>> outputs{{urdf_path.string(), out.urdf}};
  if (out.overlay) outputs.emplace_back(overlay_path.string(), *out.overlay);
  write_files_atomically(outputs);  // the URDF and its overlay together or not at all
  if (!o.quiet) {
    for (const auto& note : out.notes) std::cerr << "note: " << note << "\n";
    std::cerr << fmt::format("wrote {}{}\n", urdf_path.string(), out.overlay ? " and " + overlay_path.string() : "");
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export", "Write a description as URDF (+ overlay YAML for the rest)");
  sub->add_option("robot", o->robot, "robot description (YAML, overlay or URDF)")->required();
  sub->add_option("--urdf", o->urdf, "URDF file to write")->required();
  sub->add_option("--set", o->set, "override symbol defaults: name=value[,name=value]");
  sub->add_flag("-q,--quiet", o->quiet, "no notes");
  sub->callback([o, &run] { run = [o] { return run_export(*o); }; });
}

}  // namespace recoverdyn::cli
