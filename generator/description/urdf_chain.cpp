#include "generator/description/urdf_chain.hpp"

#include "generator/description/description_error.hpp"
#include "generator/description/exact_number.hpp"
#include "generator/description/exact_text.hpp"
#include "generator/description/urdf_frames.hpp"
#include "generator/description/urdf_messages.hpp"
#include "generator/symbolic/circle_point.hpp"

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
  void in_document_order();
  static Transform motion(const MovingBody& joint, const GiNaC::ex& value);
  MovingBody moving_joint(const urdf::Joint& joint, const std::string& field);
  void walk(const urdf::Link& link, std::size_t owner, const Transform& in_owner, std::set<std::string>& seen);
  void choose_tool(Chain& chain);
  void choose_end_effectors(Chain& chain);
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

// The bodies of a tree renumbered depth first with the children of each body in document order
// (urdfdom lists a link's joints by name, and the walk follows that order, so that the notes of
// a serial chain stay as they were); parents first, lambda(i) < i.
void UrdfImporter::in_document_order() {
  std::vector<std::vector<std::size_t>> children(bodies_.size() + 1);  // [0]: the base's
  for (std::size_t k = 0; k < bodies_.size(); ++k) children[static_cast<std::size_t>(bodies_[k].parent + 1)].push_back(k);
  for (auto& c : children)
    std::stable_sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) { return bodies_[a].line < bodies_[b].line; });
  std::vector<MovingBody> ordered;
  std::vector<int> new_index(bodies_.size(), -1);
  std::vector<std::size_t> stack(children[0].rbegin(), children[0].rend());
  while (!stack.empty()) {
    const std::size_t k = stack.back();
    stack.pop_back();
    new_index[k] = static_cast<int>(ordered.size());
    ordered.push_back(bodies_[k]);
    if (ordered.back().parent >= 0) ordered.back().parent = new_index[static_cast<std::size_t>(ordered.back().parent)];
    stack.insert(stack.end(), children[k + 1].rbegin(), children[k + 1].rend());
  }
  bodies_ = std::move(ordered);
}

// The motion of a joint at a fixed value: a turn by `value` about the axis (revolute, exact
// through the angle's circle point: R = c 1 + s [a]x + (1 - c) a a^T) or a slide along it.
Transform UrdfImporter::motion(const MovingBody& joint, const ex& value) {
  Transform t;
  const matrix& a = joint.axis;
  if (joint.joint_type == "prismatic") {
    for (unsigned i = 0; i < 3; ++i) t.translation(i, 0) = value * a(i, 0);
    return t;
  }
  auto [c, s] = circle_point(value);
  const matrix cross{{0, -a(2, 0), a(1, 0)}, {a(2, 0), 0, -a(0, 0)}, {-a(1, 0), a(0, 0), 0}};
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      t.rotation(i, j) = GiNaC::normal((i == j ? c : ex(0)) + s * cross(i, j) + (1 - c) * a(i, 0) * a(j, 0));
  return t;
}

// Type and axis of a moving joint (the axis an exact unit vector; a rational multiple of one is
// normalized).
MovingBody UrdfImporter::moving_joint(const urdf::Joint& joint, const std::string& field) {
  MovingBody next;
  if (joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS) next.joint_type = "revolute";
  else if (joint.type == urdf::Joint::PRISMATIC) next.joint_type = "prismatic";
  else fail(field, "joint type not supported (revolute, continuous, prismatic and fixed joints only)");
  matrix a = position(joint.axis, field + " axis");
  ex n2 = GiNaC::normal(a(0, 0) * a(0, 0) + a(1, 0) * a(1, 0) + a(2, 0) * a(2, 0));
  if (n2.is_zero()) fail(field + " axis", "the axis is the zero vector");
  ex n = GiNaC::sqrt(n2);
  if (!GiNaC::is_a<numeric>(n) || !GiNaC::ex_to<numeric>(n).is_rational())
    fail(field + " axis", "the axis must be an exact unit vector (e.g. 0 0 1 or 0.6 0.8 0); rotate the joint origin so the axis is a coordinate axis");
  for (unsigned i = 0; i < 3; ++i) a(i, 0) = a(i, 0) / n;
  next.axis = a;
  return next;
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
    const std::string owner_name = owner == 0 ? base_.link_name : body(owner).link_name;
    if (joint->type == urdf::Joint::FIXED) {  // a mimic tag on a fixed joint moves nothing
      notes_.push_back("fixed joint '" + joint->name + "': link '" + child->name + "' merged into '" + owner_name + "'");
      walk(*child, owner, origin, seen);
      continue;
    }
    MovingBody next = moving_joint(*joint, field);
    if (joint->mimic) {
      const urdf::JointMimic& mimic = *joint->mimic;
      const std::string rule = "q = " + shortest_double_text(mimic.multiplier) + " " + mimic.joint_name + " + " +
                               shortest_double_text(mimic.offset);
      if (options_.mimic == MimicJoints::reject)
        fail(field + " mimic",
             "a mimic joint (" + rule + ") is not supported as a constraint; import it with mimic: fixed (held at its "
             "offset, merged like a fixed joint) or mimic: independent (a coordinate of its own)");
      if (options_.mimic == MimicJoints::fixed) {
        ex offset = exact(mimic.offset, field + " mimic offset");
        if (next.joint_type == "revolute") offset = snap_angle_to_pi_multiple(offset);  // as rpy angles are
        origin = compose(origin, motion(next, offset));
        const ex quarter_turns = offset / (GiNaC::Pi / 2);
        if (next.joint_type == "revolute" &&
            !(GiNaC::is_a<numeric>(quarter_turns) && GiNaC::ex_to<numeric>(quarter_turns).is_integer()))
          approximated_.insert(field + " mimic offset");
        notes_.push_back("mimic joint '" + joint->name + "' (" + rule + ") held fixed at its offset: link '" + child->name +
                         "' merged into '" + owner_name + "'");
        walk(*child, owner, origin, seen);
        continue;
      }
      notes_.push_back("mimic joint '" + joint->name + "' (" + rule + ") imported as an independent coordinate");
    }
    next.link_name = sanitized(child->name);
    next.joint_name = sanitized(joint->name);
    next.line = line_;
    next.parent = static_cast<int>(owner) - 1;
    next.placement_translation = origin.translation;
    next.placement_rotation = rotation_from_exact(origin.rotation);
    if (!next.placement_rotation.exact) approximated_.insert(field);
    if (joint->dynamics) {
      if (joint->dynamics->damping != 0) next.damping = exact(joint->dynamics->damping, field + " damping");
      if (joint->dynamics->friction != 0) next.friction = exact(joint->dynamics->friction, field + " friction");
    }
    if (joint->limits) ++limited_joints_;
    bodies_.push_back(next);
    walk(*child, bodies_.size(), Transform{}, seen);
  }
}

Chain UrdfImporter::run(const std::string& text) {
  text_ = text;
  const ParsedUrdf parsed(text, file_);
  const urdf::ModelInterface* model = &parsed.model();
  std::string base_name = options_.base_link.value_or(model->getRoot() ? model->getRoot()->name : "");
  urdf::LinkConstSharedPtr base = model->getLink(base_name);
  if (!base) fail("base_link", "the URDF has no link '" + base_name + "'");
  if (model->getRoot() && base_name != model->getRoot()->name)
    notes_.push_back("links above the base link '" + base_name + "' are ignored");
  base_.link_name = sanitized(base_name);
  std::set<std::string> seen;
  walk(*base, 0, Transform{}, seen);
  in_document_order();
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
  for (std::size_t k = 0; k < bodies_.size(); ++k) chain.tree = chain.tree || bodies_[k].parent != static_cast<int>(k) - 1;
  if (chain.tree) choose_end_effectors(chain);
  else choose_tool(chain);
  chain.base = base_;
  chain.bodies = bodies_;
  chain.notes = notes_;
  return chain;
}

// A serial chain's tool point: a named link, or the one fixed leaf merged into the last link.
void UrdfImporter::choose_tool(Chain& chain) {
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
}

// A tree's end effectors: one per leaf body (a body no joint is mounted on), in body order, at the
// origin of its one merged fixed leaf (a tool frame) and named after it, else at the body's frame
// origin, named <link>_ee (`_ee` appended again to a name the CSV columns or a link already use).
// An end_effector_link (a link fixed to any moving body) comes first,
// so it is the tip the end_effector kernel computes; its body gets no second one.
void UrdfImporter::choose_end_effectors(Chain& chain) {
  std::set<std::string> taken = {"ee", "base"};  // CSV columns of the primary end effector and the base
  for (const MovingBody& b : bodies_) taken.insert(b.link_name);
  auto joint_columns = [](const std::string& name) {  // joint<k>_* are the joints' CSV columns
    return name.size() > 5 && name.compare(0, 5, "joint") == 0 && name.find_first_not_of("0123456789", 5) == std::string::npos;
  };
  auto add = [&](std::string name, std::size_t body, const matrix& xyz, const std::string& where) {
    while (taken.count(name) || joint_columns(name)) name += "_ee";
    taken.insert(name);
    chain.end_effectors.push_back(EndEffectorPoint{name, body, xyz});
    notes_.push_back("end effector '" + name + "': " + where);
  };
  std::optional<std::size_t> chosen;
  if (options_.end_effector_link) {
    for (std::size_t k = 0; k < bodies_.size() && !chosen; ++k)
      for (const auto& [name, t] : bodies_[k].fixed_leaves)
        if (!chosen && name == *options_.end_effector_link) {
          chosen = k;
          add(sanitized(name), k, t.translation, "the origin of link '" + name + "'");
        }
    line_ = 0;
    if (!chosen) fail("end_effector_link", "'" + *options_.end_effector_link + "' is not a leaf link fixed to a moving link");
  }
  std::vector<bool> carries(bodies_.size(), false);
  for (const MovingBody& b : bodies_)
    if (b.parent >= 0) carries[static_cast<std::size_t>(b.parent)] = true;
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    if (carries[k] || chosen == k) continue;
    const auto& leaves = bodies_[k].fixed_leaves;
    if (leaves.size() == 1)
      add(sanitized(leaves.front().first), k, leaves.front().second.translation,
          "the origin of link '" + leaves.front().first + "'");
    else
      add(bodies_[k].link_name + "_ee", k, matrix(3, 1), "the frame origin of the leaf link '" + bodies_[k].link_name + "'");
  }
}

}  // namespace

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
