// recoverdyn import ROBOT.urdf [-o ROBOT.yaml] [--overlay OVERLAY.yaml] [--base-link L]
//                   [--base-mode fixed|floating|free-floating|attitude-controlled] [--name N]
//                   [--mimic reject|fixed|independent]
// A URDF (through urdfdom) as a recoverdyn description (generator/description/urdf_reader.hpp),
// completed by an optional overlay (overlay.hpp). The result is validated by the YAML reader
// before anything is written; notes (ignored meshes, merged fixed joints) go to stderr.
#include "generator/cli/cli_common.hpp"
#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/overlay.hpp"
#include "generator/description/urdf_reader.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace recoverdyn::cli {

namespace {

struct ImportOptions {
  std::string urdf;
  std::string output;
  std::string overlay;
  std::string base_link, base_mode, name, end_effector_link, mimic;
  bool quiet = false;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DescriptionError(path, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

int run_import(const ImportOptions& o) {
  Overlay overlay;
  if (!o.overlay.empty()) {
    overlay = parse_overlay_for(read_text(o.overlay), o.overlay, o.urdf);
  } else {
    overlay.file = o.urdf;
    overlay.urdf_path = o.urdf;
  }
  // Command-line choices win over the overlay's.
  if (!o.base_link.empty()) overlay.options.base_link = o.base_link;
  if (!o.base_mode.empty()) overlay.options.base_mode = o.base_mode;
  if (!o.name.empty()) overlay.options.robot_name = o.name;
  if (!o.end_effector_link.empty()) overlay.options.end_effector_link = o.end_effector_link;
  if (!o.mimic.empty()) overlay.options.mimic = *mimic_joints_from_text(o.mimic);
  UrdfImport imported = import_with_overlay(overlay, read_text(o.urdf));
  if (!o.base_mode.empty()) imported.description["base"]["mode"] = o.base_mode;
  std::string text = description_yaml_text(imported, o.urdf);
  // The written file must read back: validate the text itself.
  RobotDescription robot = parse_robot_description(text, o.output.empty() ? "<import>" : o.output);
  if (!o.quiet)
    for (const auto& note : imported.notes) std::cerr << "note: " << note << "\n";
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
  } else {
    write_file_atomically(o.output, text);
    if (!o.quiet)
      std::cerr << fmt::format("wrote {} ({}: {} joints, {} base)\n", o.output, robot.name, robot.joint_count(),
                               to_string(robot.base.mode));
  }
  return 0;
}

}  // namespace

void register_import(CLI::App& app, CommandRunner& run) {
  auto o = std::make_shared<ImportOptions>();
  CLI::App* sub = app.add_subcommand("import", "Convert a URDF (plus an optional overlay) into a recoverdyn description");
  sub->add_option("urdf", o->urdf, "URDF file")->required();
  sub->add_option("-o,--output", o->output, "description to write (YAML; default: standard output)");
  sub->add_option("--overlay", o->overlay, "overlay YAML: base mode, gravity, symbols, motors, failed joints");
  sub->add_option("--base-link", o->base_link, "the link that becomes the spacecraft base (default: the URDF root)");
  sub->add_option("--base-mode", o->base_mode, "fixed, floating, free-floating or attitude-controlled (default: fixed)")
      ->check(CLI::IsMember({"fixed", "free-flying", "floating", "free-floating", "attitude-controlled", "reaction-wheel"}));
  sub->add_option("--name", o->name, "robot name (default: the URDF robot name)");
  sub->add_option("--end-effector-link", o->end_effector_link, "link whose origin is the tool point");
  sub->add_option("--mimic", o->mimic,
                  "mimic joints: reject (default), fixed (held at their offset) or independent (own coordinates)")
      ->check(CLI::IsMember({"reject", "fixed", "independent"}));
  sub->add_flag("-q,--quiet", o->quiet, "no notes");
  sub->callback([o, &run] { run = [o] { return run_import(*o); }; });
}

}  // namespace recoverdyn::cli
