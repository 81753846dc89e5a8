#include "generator/description/urdf_chain.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/exact_text.hpp"
#include "generator/symbolic/rotation.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace recoverdyn::urdf_chain {

namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::numeric;

// urdfdom reports parse errors through console_bridge and, for a malformed inertial, origin,
// axis or limit, may drop the element and go on; every error it logs is collected here and
// turned into a DescriptionError, so nothing is silently lost.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

// 1-based line of the first `<tag name="name"` (either quote) in the text; 0 when not found.
int element_line(const std::string& text, const std::string& tag, const std::string& name) {
  for (const char* quote : {"\"", "'"}) {
    std::size_t at = 0;
    while ((at = text.find("<" + tag, at)) != std::string::npos) {
      std::size_t end = text.find('>', at);
      std::string head = text.substr(at, end == std::string::npos ? std::string::npos : end - at);
      if (head.find(std::string("name=") + quote + name + quote) != std::string::npos)
        return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
      at += tag.size() + 1;
    }
  }
  return 0;
}

// The element a urdfdom message names ("Could not parse inertial element for Link [l1]",
// "Malformed axis element for joint [j2]: ..."), as (tag, name, what).
struct NamedElement {
  std::string tag, name, what;
};
std::optional<NamedElement> element_of(const std::string& message) {
  for (const char* kind : {"Link [", "link [", "Joint [", "joint ["}) {
    std::size_t at = message.find(kind);
    if (at == std::string::npos) continue;
    std::size_t open = at + std::string(kind).size(), close = message.find(']', open);
    if (close == std::string::npos) continue;
    NamedElement e;
    e.tag = (kind[0] == 'L' || kind[0] == 'l') ? "link" : "joint";
    e.name = message.substr(open, close - open);
    for (const char* what : {"inertial", "origin", "axis", "limit", "safety", "calibration", "mimic", "joint_dynamics", "visual", "collision"})
      if (message.find(what) != std::string::npos) { e.what = what; break; }
    return e;
  }
  return std::nullopt;
}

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

class UrdfImporter {
 public:
  UrdfImporter(std::string file, const UrdfImportOptions& options) : file_(std::move(file)), options_(options) {}

  Chain run(const std::string& text);

 private:
  std::string file_;
  UrdfImportOptions options_;
  std::string text_;  // the URDF, for the lines of elements named in messages
  int line_ = 0;      // line of the element being read
  std::vector<std::string> notes_;
  MovingBody base_;
  std::vector<MovingBody> bodies_;
  std::set<std::string> approximated_;
  int limited_joints_ = 0;

  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw DescriptionError(file_, line_, field, why);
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
  line_ = element_line(text_, "link", link.name);
  add_inertial(link, body(owner), in_owner);
  if (link.child_joints.empty() && owner > 0 && sanitized(link.name) != body(owner).link_name)
    body(owner).fixed_leaves.emplace_back(link.name, in_owner);
  for (const auto& joint : link.child_joints) {
    if (!joint) continue;
    std::string field = "joint '" + joint->name + "'";
    line_ = element_line(text_, "joint", joint->name);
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
    next.line = line_;
    next.placement_translation = origin.translation;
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
    if (joint->mimic)
      fail(field + " mimic", "mimic joints (a joint driven by another) are not supported yet; make it fixed or remove it");
    bodies_.push_back(next);
    walk(*child, bodies_.size(), Transform{}, seen);
  }
}

Chain UrdfImporter::run(const std::string& text) {
  text_ = text;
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
  std::vector<std::string> errors;  // urdfdom's logged errors
  {
    CollectingOutput output;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&output);
    std::string thrown;
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      thrown = e.what();
      model.reset();
    }
    console_bridge::useOutputHandler(previous);
    if (!thrown.empty()) output.errors.push_back(thrown);
    errors = output.errors;
    if (!model && errors.empty())
      fail("", "not a valid URDF file" + (output.warnings.empty() ? std::string() : ": " + output.warnings.front()));
  }
  // Every link must hang below the root through the joints. parseURDF accepts joint loops that
  // are disconnected from the root (e.g. a joint whose parent and child are the same link); the
  // walk below would silently drop those links and joints (fuzz finding,
  // tests/data/fuzz/urdf/joint_with_itself_as_parent.urdf).
  if (model && model->getRoot()) {
    std::set<std::string> reached;
    std::vector<urdf::LinkConstSharedPtr> open{model->getRoot()};
    while (!open.empty()) {
      urdf::LinkConstSharedPtr link = open.back();
      open.pop_back();
      if (!link || !reached.insert(link->name).second) continue;
      for (const auto& child : link->child_links) open.push_back(child);
    }
    for (const auto& [name, link] : model->links_) {
      if (reached.count(name)) continue;
      line_ = element_line(text, "link", name);
      fail("link '" + name + "'", "not connected to the root link '" + model->getRoot()->name +
                                      "' through the joints (a joint loop, or a joint whose parent is its own child)");
    }
  }
  // Any error urdfdom logged is the user's, even when it still returned a model: it may have
  // dropped the element it could not read (a link's inertial, a joint's limit).
  if (!errors.empty()) {
    std::string reason;
    std::optional<NamedElement> named;
    for (const auto& m : errors) {
      reason += (reason.empty() ? "" : "; ") + m;
      if (!named) named = element_of(m);
    }
    if (named) {
      std::string field = named->tag + " '" + named->name + "'" + (named->what.empty() ? "" : " " + named->what);
      throw DescriptionError(file_, element_line(text, named->tag, named->name), field, reason);
    }
    fail("", "not a valid URDF file: " + reason);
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
    notes_.push_back(f + ": a rotation that is not a composition of quarter turns is kept exactly as a rational point of the circle (angle within 1e-12 rad)");

  Chain chain;
  chain.file = file_;
  chain.robot_name = sanitized(options_.robot_name.value_or(model->getName().empty() ? "urdf_robot" : model->getName()));
  chain.base_mode = options_.base_mode.value_or("fixed");
  chain.moving_base = chain.base_mode != "fixed" && chain.base_mode != "free-flying";
  base_.line = element_line(text_, "link", base_name);
  line_ = base_.line;
  if (chain.moving_base && (!base_.mass.any || base_.mass.mass.is_zero()))
    fail("link '" + base_name + "'", "a " + chain.base_mode + " base needs a mass (an <inertial> on the base link)");
  for (const MovingBody& b : bodies_) {
    line_ = b.line;
    if (!b.mass.any) fail("link '" + b.link_name + "'", "a moving link needs an <inertial> (mass and inertia)");
  }
  // The tool point: a named link, or the one fixed leaf merged into the last link.
  const MovingBody& last = bodies_.back();
  std::optional<Transform> tool;
  if (options_.end_effector_link) {
    for (const auto& [name, t] : last.fixed_leaves)
      if (name == *options_.end_effector_link) tool = t;
    line_ = 0;
    if (!tool) fail("end_effector_link", "'" + *options_.end_effector_link + "' is not a link fixed to the last moving link");
  } else if (last.fixed_leaves.size() == 1) {
    tool = last.fixed_leaves.front().second;
    notes_.push_back("end effector: the origin of link '" + last.fixed_leaves.front().first + "'");
  }
  if (tool) chain.tool = tool->translation;
  chain.base = base_;
  chain.bodies = bodies_;
  chain.notes = notes_;
  return chain;
}

}  // namespace

void MassProperties::add(const ex& m, const matrix& com, const matrix& inertia_cm) {
  any = true;
  mass += m;
  ex c2 = com(0, 0) * com(0, 0) + com(1, 0) * com(1, 0) + com(2, 0) * com(2, 0);
  for (unsigned i = 0; i < 3; ++i) {
    first_moment(i, 0) += m * com(i, 0);
    for (unsigned j = 0; j < 3; ++j)
      inertia_at_origin(i, j) += inertia_cm(i, j) + m * ((i == j ? c2 : ex(0)) - com(i, 0) * com(j, 0));
  }
}

matrix MassProperties::com() const {
  matrix c(3, 1);
  if (!mass.is_zero())
    for (unsigned i = 0; i < 3; ++i) c(i, 0) = GiNaC::normal(first_moment(i, 0) / mass);
  return c;
}

matrix MassProperties::inertia_about_com() const {
  matrix c = com();
  ex c2 = c(0, 0) * c(0, 0) + c(1, 0) * c(1, 0) + c(2, 0) * c(2, 0);
  matrix out(3, 3);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      out(i, j) = GiNaC::normal(inertia_at_origin(i, j) - mass * ((i == j ? c2 : ex(0)) - c(i, 0) * c(j, 0)));
  return out;
}

std::string sanitized(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

Chain read_chain(const std::string& urdf_text, const std::string& file, const UrdfImportOptions& options) {
  return UrdfImporter(file, options).run(urdf_text);
}

}  // namespace recoverdyn::urdf_chain
