#include "generator/description/urdf_reader.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/description/exact_text.hpp"
#include "generator/symbolic/rotation.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace recoverdyn {

namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;

// urdfdom reports parse errors through console_bridge; they are collected for the message
// instead of going to stderr.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages += (messages.empty() ? "" : "; ") + text;
  }
  std::string messages;
};

struct Transform {  // x_parent = rotation x_child + translation
  matrix rotation = GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3));
  matrix translation{3, 1};
};

Transform compose(const Transform& a, const Transform& b) {
  Transform t;
  t.rotation = a.rotation.mul(b.rotation);
  t.translation = a.rotation.mul(b.translation).add(a.translation);
  for (unsigned i = 0; i < 3; ++i) {
    t.translation(i, 0) = GiNaC::normal(t.translation(i, 0));
    for (unsigned j = 0; j < 3; ++j) t.rotation(i, j) = GiNaC::normal(t.rotation(i, j));
  }
  return t;
}

bool is_identity(const Transform& t) {
  for (unsigned i = 0; i < 3; ++i) {
    if (!t.translation(i, 0).is_zero()) return false;
    for (unsigned j = 0; j < 3; ++j)
      if (!GiNaC::normal(t.rotation(i, j) - (i == j ? 1 : 0)).is_zero()) return false;
  }
  return true;
}

double to_double(const ex& e) { return GiNaC::ex_to<numeric>(GiNaC::evalf(e)).to_double(); }

std::optional<ex> quarter_turn(double angle) {
  double k = std::round(angle / (M_PI / 4));
  if (!std::isfinite(angle) || std::abs(angle - k * (M_PI / 4)) > 1e-9 || std::abs(k) > 8) return std::nullopt;
  return ex(numeric(static_cast<long>(k), 4) * GiNaC::Pi);
}

// ZYX angles (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation given as doubles.
std::array<double, 3> rpy_of(const double r[3][3]) {
  double roll, pitch, yaw;
  if (std::abs(r[2][0]) >= 1 - 1e-12) {  // gimbal lock: yaw = 0 by choice
    pitch = r[2][0] < 0 ? M_PI / 2 : -M_PI / 2;
    yaw = 0;
    roll = std::atan2(-r[1][2], r[1][1]);
  } else {
    pitch = -std::asin(r[2][0]);
    roll = std::atan2(r[2][1], r[2][2]);
    yaw = std::atan2(r[1][0], r[0][0]);
  }
  return {roll, pitch, yaw};
}

// An exact rotation and its rpy texts: quarter-turn angles exactly, other angles as the
// shortest decimals of their doubles (`exact` false then).
struct ExactRotation {
  matrix rotation{3, 3};
  std::array<ex, 3> rpy;
  bool exact = true;
};

ExactRotation rotation_from_doubles(const double r[3][3]) {
  std::array<double, 3> angles = rpy_of(r);
  ExactRotation out;
  for (int k = 0; k < 3; ++k) {
    if (auto q = quarter_turn(angles[k])) {
      out.rpy[k] = *q;
    } else {
      out.rpy[k] = *exact_decimal_of_double(angles[k]);
      out.exact = false;
    }
  }
  out.rotation = rpy_rotation(out.rpy[0], out.rpy[1], out.rpy[2]);
  if (out.exact) {  // the snapped angles must reproduce the rotation
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (std::abs(to_double(out.rotation(i, j)) - r[i][j]) > 1e-9) out.exact = false;
  }
  return out;
}

ExactRotation rotation_from_quaternion(const urdf::Rotation& q) {
  double x = q.x, y = q.y, z = q.z, w = q.w;
  double n = std::sqrt(x * x + y * y + z * z + w * w);
  if (!(n > 0) || !std::isfinite(n)) { x = y = z = 0; w = 1; n = 1; }
  x /= n; y /= n; z /= n; w /= n;
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  return rotation_from_doubles(r);
}

// rpy of an exact rotation (a product of URDF rotations): exact when it is a composition of
// quarter turns, checked exactly.
ExactRotation rotation_from_exact(const matrix& rotation) {
  double r[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = to_double(rotation(i, j));
  ExactRotation out = rotation_from_doubles(r);
  if (out.exact) {
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        if (!GiNaC::normal(out.rotation(i, j) - rotation(i, j)).is_zero()) out.exact = false;
  }
  if (!out.exact) out.rotation = rotation;
  return out;
}

std::string text_of(const ex& value) {
  auto t = exact_number_text(value);
  if (!t) throw std::logic_error("urdf import: a number without exact text");
  return *t;
}

YAML::Node flow_list(std::initializer_list<std::string> items) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& i : items) n.push_back(i);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node vector_node(const matrix& v) { return flow_list({text_of(v(0, 0)), text_of(v(1, 0)), text_of(v(2, 0))}); }

std::string sanitized(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

// Mass, CM and inertia about the CM of a body, in one frame; exact.
struct MassProperties {
  ex mass = 0;
  matrix first_moment{3, 1};          // sum m c
  matrix inertia_at_origin{3, 3};     // sum (I_cm + m (|c|^2 1 - c c^T)), about the frame origin
  bool any = false;

  void add(const ex& m, const matrix& com, const matrix& inertia_cm) {
    any = true;
    mass += m;
    ex c2 = com(0, 0) * com(0, 0) + com(1, 0) * com(1, 0) + com(2, 0) * com(2, 0);
    for (unsigned i = 0; i < 3; ++i) {
      first_moment(i, 0) += m * com(i, 0);
      for (unsigned j = 0; j < 3; ++j)
        inertia_at_origin(i, j) += inertia_cm(i, j) + m * ((i == j ? c2 : ex(0)) - com(i, 0) * com(j, 0));
    }
  }
  matrix com() const {
    matrix c(3, 1);
    if (!mass.is_zero())
      for (unsigned i = 0; i < 3; ++i) c(i, 0) = GiNaC::normal(first_moment(i, 0) / mass);
    return c;
  }
  matrix inertia_about_com() const {
    matrix c = com();
    ex c2 = c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0) + c(2, 0) * c(2, 0);
    matrix out(3, 3);
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        out(i, j) = GiNaC::normal(inertia_at_origin(i, j) - mass * ((i == j ? c2 : ex(0)) - c(i, 0) * c(j, 0)));
    return out;
  }
};

struct MovingBody {
  std::string link_name;
  std::string joint_name;
  std::string joint_type;  // revolute | prismatic
  Transform placement;     // joint frame in the parent body's frame
  ExactRotation placement_rotation;
  matrix axis{3, 1};
  MassProperties mass;
  std::optional<ex> damping, friction;
  std::vector<std::pair<std::string, Transform>> fixed_leaves;  // merged leaf links (tool frames)
};

class UrdfImporter {
 public:
  UrdfImporter(std::string file, const UrdfImportOptions& options) : file_(std::move(file)), options_(options) {}

  UrdfImport run(const std::string& text);

 private:
  std::string file_;
  UrdfImportOptions options_;
  std::vector<std::string> notes_;
  MovingBody base_;
  std::vector<MovingBody> bodies_;
  std::set<std::string> approximated_;
  int limited_joints_ = 0;

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw DescriptionError(file_, 0, field, why);
  }
  ex exact(double v, const std::string& field) const {
    auto n = exact_decimal_of_double(v);
    if (!n) fail(field, "not a finite number");
    return *n;
  }
  matrix position(const urdf::Vector3& v, const std::string& field) const {
    return matrix{{exact(v.x, field)}, {exact(v.y, field)}, {exact(v.z, field)}};
  }
  Transform pose(const urdf::Pose& p, const std::string& field) {
    Transform t;
    t.translation = position(p.position, field + " origin xyz");
    ExactRotation r = rotation_from_quaternion(p.rotation);
    if (!r.exact) approximated_.insert(field);
    t.rotation = r.rotation;
    return t;
  }
  void add_inertial(const urdf::Link& link, MovingBody& owner, const Transform& in_owner);
  void walk(const urdf::Link& link, std::size_t owner, const Transform& in_owner, std::set<std::string>& seen);
  MovingBody& body(std::size_t owner) { return owner == 0 ? base_ : bodies_[owner - 1]; }
};

void UrdfImporter::add_inertial(const urdf::Link& link, MovingBody& owner, const Transform& in_owner) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  std::string field = "link '" + link.name + "' inertial";
  ex m = exact(in.mass, field + " mass");
  if (GiNaC::ex_to<numeric>(m) < 0) fail(field + " mass", "mass must not be negative");
  matrix tensor{{exact(in.ixx, field), exact(in.ixy, field), exact(in.ixz, field)},
                {exact(in.ixy, field), exact(in.iyy, field), exact(in.iyz, field)},
                {exact(in.ixz, field), exact(in.iyz, field), exact(in.izz, field)}};
  Transform frame = compose(in_owner, pose(in.origin, field));
  // I in the owner's axes: R I R^T with R the inertial frame's rotation in the owner frame.
  matrix rotated = frame.rotation.mul(tensor).mul(frame.rotation.transpose());
  owner.mass.add(m, frame.translation, rotated);
}

void UrdfImporter::walk(const urdf::Link& link, std::size_t owner, const Transform& in_owner,
                        std::set<std::string>& seen) {
  if (!seen.insert(link.name).second) fail("link '" + link.name + "'", "the link graph has a cycle");
  add_inertial(link, body(owner), in_owner);
  if (link.child_joints.empty() && owner > 0 && sanitized(link.name) != body(owner).link_name)
    body(owner).fixed_leaves.emplace_back(link.name, in_owner);
  for (const auto& joint : link.child_joints) {
    if (!joint) continue;
    std::string field = "joint '" + joint->name + "'";
    urdf::LinkConstSharedPtr child;
    for (const auto& l : link.child_links)
      if (l && l->name == joint->child_link_name) child = l;
    if (!child) fail(field, "child link '" + joint->child_link_name + "' not found");
    Transform origin = compose(in_owner, pose(joint->parent_to_joint_origin_transform, field));
    if (joint->type == urdf::Joint::FIXED) {
      notes_.push_back("fixed joint '" + joint->name + "': link '" + child->name + "' merged into '" +
                       (owner == 0 ? base_.link_name : body(owner).link_name) + "'");
      walk(*child, owner, origin, seen);
      continue;
    }
    MovingBody next;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) next.joint_type = "revolute";
    else if (joint->type == urdf::Joint::PRISMATIC) next.joint_type = "prismatic";
    else fail(field, "joint type not supported (revolute, continuous, prismatic and fixed joints only)");
    if (owner < bodies_.size())
      fail(field, "the chain branches at link '" + link.name + "' (recoverdyn models serial chains): '" +
                      bodies_[owner].joint_name + "' and '" + sanitized(joint->name) + "' both move links below it");
    next.link_name = sanitized(child->name);
    next.joint_name = sanitized(joint->name);
    next.placement = origin;
    next.placement_rotation = rotation_from_exact(origin.rotation);
    if (!next.placement_rotation.exact) approximated_.insert(field);
    // The axis must be an exact unit vector; a rational multiple of one is normalized.
    matrix a = position(joint->axis, field + " axis");
    ex n2 = GiNaC::normal(a(0, 0) * a(0, 0) + a(1, 0) * a(1, 0) + a(2, 0) * a(2, 0));
    if (n2.is_zero()) fail(field + " axis", "the axis is the zero vector");
    ex n = GiNaC::sqrt(n2);
    if (!GiNaC::is_a<numeric>(n) || !GiNaC::ex_to<numeric>(n).is_rational())
      fail(field + " axis", "the axis must be an exact unit vector (e.g. 0 0 1 or 0.6 0.8 0); rotate the joint origin so the axis is a coordinate axis");
    for (unsigned i = 0; i < 3; ++i) a(i, 0) = a(i, 0) / n;
    next.axis = a;
    if (joint->dynamics) {
      if (joint->dynamics->damping != 0) next.damping = exact(joint->dynamics->damping, field + " damping");
      if (joint->dynamics->friction != 0) next.friction = exact(joint->dynamics->friction, field + " friction");
    }
    if (joint->limits) ++limited_joints_;
    if (joint->mimic) notes_.push_back(field + ": mimic ignored (modelled as an independent joint)");
    bodies_.push_back(next);
    walk(*child, bodies_.size(), Transform{}, seen);
  }
}

UrdfImport UrdfImporter::run(const std::string& text) {
  urdf::ModelInterfaceSharedPtr model;
  // urdfdom links hold their children by shared_ptr, so a URDF whose joints form a loop (a link
  // that is its own parent, which parseURDF accepts) gives a model that never frees itself
  // (LeakSanitizer, urdf fuzzer). Cut the parent/child pointers when the model is dropped.
  struct ReleaseLinkGraph {
    urdf::ModelInterfaceSharedPtr& model;
    ~ReleaseLinkGraph() {
      if (!model) return;
      for (auto& [name, link] : model->links_) {
        if (!link) continue;
        link->child_links.clear();
        link->child_joints.clear();
        link->parent_joint.reset();
      }
    }
  } release_link_graph{model};
  {
    CollectingOutput output;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&output);
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      output.messages += (output.messages.empty() ? "" : "; ") + std::string(e.what());
      model.reset();
    }
    console_bridge::useOutputHandler(previous);
    if (!model) fail("", "not a valid URDF file" + (output.messages.empty() ? std::string() : ": " + output.messages));
  }
  // Every link must hang below the root through the joints. parseURDF accepts joint loops that
  // are disconnected from the root (e.g. a joint whose parent and child are the same link); the
  // walk below would silently drop those links and joints (fuzz finding,
  // tests/data/fuzz/urdf/joint_with_itself_as_parent.urdf).
  if (model->getRoot()) {
    std::set<std::string> reached;
    std::vector<urdf::LinkConstSharedPtr> open{model->getRoot()};
    while (!open.empty()) {
      urdf::LinkConstSharedPtr link = open.back();
      open.pop_back();
      if (!link || !reached.insert(link->name).second) continue;
      for (const auto& child : link->child_links) open.push_back(child);
    }
    for (const auto& [name, link] : model->links_)
      if (!reached.count(name))
        fail("link '" + name + "'", "not connected to the root link '" + model->getRoot()->name +
                                        "' through the joints (a joint loop, or a joint whose parent is its own child)");
  }
  std::string base_name = options_.base_link.value_or(model->getRoot() ? model->getRoot()->name : "");
  urdf::LinkConstSharedPtr base = model->getLink(base_name);
  if (!base) fail("base_link", "the URDF has no link '" + base_name + "'");
  if (model->getRoot() && base_name != model->getRoot()->name)
    notes_.push_back("links above the base link '" + base_name + "' are ignored");
  base_.link_name = sanitized(base_name);
  std::set<std::string> seen;
  walk(*base, 0, Transform{}, seen);
  if (bodies_.empty()) fail("", "no revolute, continuous or prismatic joint below the base link '" + base_name + "'");
  std::size_t visuals = 0;
  for (const auto& [name, link] : model->links_)
    if (link && (!link->visual_array.empty() || !link->collision_array.empty() || link->visual || link->collision)) ++visuals;
  if (visuals) notes_.push_back("visual and collision geometry (meshes) of " + std::to_string(visuals) + " links ignored");
  if (limited_joints_) notes_.push_back("joint limits of " + std::to_string(limited_joints_) + " joints ignored");
  for (const auto& f : approximated_)
    notes_.push_back(f + ": an angle that is not a multiple of pi/4 is taken as its shortest decimal (not exact)");

  std::string mode = options_.base_mode.value_or("fixed");
  bool moving = mode != "fixed" && mode != "free-flying";
  YAML::Node root;
  root["robot"] = sanitized(options_.robot_name.value_or(model->getName().empty() ? "urdf_robot" : model->getName()));
  root["description"] = "imported from " + file_;
  root["geometry"] = "spatial";
  YAML::Node base_node;
  base_node["mode"] = mode;
  matrix base_com = base_.mass.com();
  if (moving) {
    if (!base_.mass.any || base_.mass.mass.is_zero())
      fail("link '" + base_name + "'", "a " + mode + " base needs a mass (an <inertial> on the base link)");
    base_node["mass"] = text_of(base_.mass.mass);
    matrix i = base_.mass.inertia_about_com();
    base_node["inertia"] = flow_list({text_of(i(0, 0)), text_of(i(1, 1)), text_of(i(2, 2)), text_of(i(0, 1)),
                                      text_of(i(0, 2)), text_of(i(1, 2))});
  }
  root["base"] = base_node;
  if (moving && !(base_com(0, 0).is_zero() && base_com(1, 0).is_zero() && base_com(2, 0).is_zero())) {
    // The base frame origin is the base CM (description format); the URDF base link frame sits
    // at -c from it, with the same axes.
    YAML::Node mount;
    mount["xyz"] = flow_list({text_of(-base_com(0, 0)), text_of(-base_com(1, 0)), text_of(-base_com(2, 0))});
    mount["rpy"] = flow_list({"0", "0", "0"});
    mount.SetStyle(YAML::EmitterStyle::Flow);
    root["mount"] = mount;
  }
  YAML::Node links(YAML::NodeType::Sequence);
  for (const MovingBody& b : bodies_) {
    YAML::Node l;
    l["name"] = b.link_name;
    YAML::Node joint;
    joint["name"] = b.joint_name;
    joint["type"] = b.joint_type;
    joint["xyz"] = vector_node(b.placement.translation);
    const auto& rpy = b.placement_rotation.rpy;
    joint["rpy"] = flow_list({text_of(rpy[0]), text_of(rpy[1]), text_of(rpy[2])});
    joint["axis"] = vector_node(b.axis);
    joint.SetStyle(YAML::EmitterStyle::Flow);
    l["joint"] = joint;
    if (!b.mass.any) fail("link '" + b.link_name + "'", "a moving link needs an <inertial> (mass and inertia)");
    l["mass"] = text_of(b.mass.mass);
    l["com"] = vector_node(b.mass.com());
    matrix i = b.mass.inertia_about_com();
    l["inertia"] = flow_list({text_of(i(0, 0)), text_of(i(1, 1)), text_of(i(2, 2)), text_of(i(0, 1)),
                              text_of(i(0, 2)), text_of(i(1, 2))});
    if (b.damping || b.friction) {
      YAML::Node f;
      if (b.damping) f["viscous"] = text_of(*b.damping);
      if (b.friction) f["coulomb"] = text_of(*b.friction);
      f.SetStyle(YAML::EmitterStyle::Flow);
      l["friction"] = f;
    }
    links.push_back(l);
  }
  root["links"] = links;
  // The tool point: a named link, or the one fixed leaf merged into the last link.
  const MovingBody& last = bodies_.back();
  std::optional<Transform> tool;
  if (options_.end_effector_link) {
    for (const auto& [name, t] : last.fixed_leaves)
      if (name == *options_.end_effector_link) tool = t;
    if (!tool) fail("end_effector_link", "'" + *options_.end_effector_link + "' is not a link fixed to the last moving link");
  } else if (last.fixed_leaves.size() == 1) {
    tool = last.fixed_leaves.front().second;
    notes_.push_back("end effector: the origin of link '" + last.fixed_leaves.front().first + "'");
  }
  if (tool && !is_identity(Transform{GiNaC::ex_to<matrix>(GiNaC::unit_matrix(3)), tool->translation})) {
    YAML::Node ee;
    ee["xyz"] = vector_node(tool->translation);
    ee.SetStyle(YAML::EmitterStyle::Flow);
    root["end_effector"] = ee;
  }
  return UrdfImport{root, notes_};
}

}  // namespace

UrdfImport import_urdf(const std::string& urdf_text, const std::string& file, const UrdfImportOptions& options) {
  return UrdfImporter(file, options).run(urdf_text);
}

std::string description_yaml_text(const UrdfImport& imported, const std::string& source) {
  YAML::Emitter out;
  out << imported.description;
  std::string text = "# Imported by `recoverdyn import` from " + source + "\n";
  for (const auto& note : imported.notes) text += "# note: " + note + "\n";
  return text + out.c_str() + "\n";
}

bool is_urdf_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
}

RobotDescription parse_urdf_description(const std::string& urdf_text, const std::string& file,
                                        const UrdfImportOptions& options) {
  UrdfImport imported = import_urdf(urdf_text, file, options);
  YAML::Emitter out;
  out << imported.description;
  return parse_robot_description(out.c_str(), file + " (imported)");
}

RobotDescription read_urdf_description(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw DescriptionError(path, 0, "", "cannot open the file (not a regular file)");
  std::ifstream in(path);
  if (!in) throw DescriptionError(path, 0, "", "cannot open the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_urdf_description(buffer.str(), path);
}

}  // namespace recoverdyn
