// The YAML description reader (docs/description_format.md), shared by its source files:
// description_reader.cpp reads the document and the chain of links, description_fields.cpp the
// numbers, symbols, vectors and placements every section uses, description_link_data.cpp the
// base, motors, DH rows, link-origin inertial parameters and drive data. Internal to
// generator/description; the entry points are description_reader.hpp.
#pragma once

#include "generator/description/description_error.hpp"
#include "generator/description/dh_parameters.hpp"
#include "generator/description/robot_description.hpp"
#include "support/yaml/field_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace recoverdyn::description_reading {

using GiNaC::ex;
using GiNaC::numeric;
using yaml::line_of;

// Coordinate names a joint may not take: the base's.
inline const std::set<std::string>& base_coordinate_names() {
  static const std::set<std::string> names = {"x0", "y0", "z0", "theta0", "rx0", "ry0", "rz0"};
  return names;
}

class Reader : public yaml::FieldReader {
 public:
  explicit Reader(std::string file) : FieldReader(std::move(file)) {}

  RobotDescription read(const std::string& text) { return read_root(parse(text)); }
  RobotDescription read_root(const YAML::Node& root);

  void raise(int line, const std::string& field, const std::string& reason) const override {
    throw DescriptionError(file(), line, field, reason);
  }

 private:
  RobotDescription robot_;
  std::vector<Parameter> planar_r_;  // r_i of each planar link, for the next joint's placement
  std::vector<bool> planar_r_given_;
  YAML::Node links_node_;  // the `links` list, for a child's look at its parent's entry
  std::optional<DhConvention> dh_convention_;  // links given as a DH table (dh_parameters.hpp)
  std::vector<DhRow> dh_rows_;

  void collect_symbols(const YAML::Node& node, const std::string& where);
  ex number(const YAML::Node& node, const std::string& field) const;
  Parameter parameter(const YAML::Node& node, const std::string& field) const;
  Parameter constant(const ex& v) const { return Parameter{v, std::nullopt, v}; }
  Vector3P vector3(const YAML::Node& node, const std::string& field, bool angles = false) const;
  std::array<ex, 3> axis(const YAML::Node& node, const std::string& field, bool planar) const;
  std::string identifier(const YAML::Node& node, const std::string& field) const;
  void check_mass(const Parameter& p, const YAML::Node& node, const std::string& field, bool allow_zero) const;
  void check_spatial_inertia(const std::array<Parameter, 6>& inertia, const YAML::Node& node,
                             const std::string& field) const;
  ex value_of(const Parameter& p) const { return p.expr.subs(robot_.default_substitution()); }

  void read_base(const YAML::Node& node);
  MotorDescription read_motor(const YAML::Node& node, const std::string& field, bool planar) const;
  void read_links(const YAML::Node& node);
  // Parts of one link entry: its joint (name, type, placement; returns the `joint` node, for
  // messages), a planar link's l, r, m, I, a spatial link's mass, CM and inertia.
  YAML::Node read_joint(const YAML::Node& node, const std::string& field, std::size_t index, bool planar,
                        LinkDescription& link, std::set<std::string>& names) const;
  void read_planar_link(const YAML::Node& node, const std::string& field, std::size_t index, std::size_t count,
                        LinkDescription& link);
  void read_spatial_inertial(const YAML::Node& node, const std::string& field, InertialData& in) const;
  void read_gravity(const YAML::Node& node);
  JointPlacement read_placement(const YAML::Node& node, const std::string& field, bool planar) const;
  // Optional hooks of spatial links: DH-table rows, link-origin inertial parameters, drive data.
  void read_dh_row(const YAML::Node& node, const std::string& field, LinkDescription& link);
  void read_link_origin_inertial(const YAML::Node& node, const std::string& field, InertialData& in) const;
  void read_drive_and_load(const YAML::Node& node, const std::string& field, LinkDescription& link) const;
  void apply_dh_table();
  // Trees (description_tree.cpp): a link's `parent` and branch `mount`, and `end_effectors`.
  void read_parent(const YAML::Node& node, const std::string& field, std::size_t index, LinkDescription& link) const;
  void read_end_effectors(const YAML::Node& node);
};


}  // namespace recoverdyn::description_reading
