#include "generator/description/urdf_messages.hpp"

#include "generator/description/description_error.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

namespace recoverdyn::urdf_chain {

namespace {

// Collects what urdfdom logs through console_bridge while it parses.
class CollectingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;
};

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

}  // namespace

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

ParsedUrdf::ParsedUrdf(const std::string& text, const std::string& file) {
  std::vector<std::string> errors;  // urdfdom's logged errors
  {
    CollectingOutput output;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&output);
    std::string thrown;
    try {
      graph_.model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      thrown = e.what();
      graph_.model.reset();
    }
    console_bridge::useOutputHandler(previous);
    if (!thrown.empty()) output.errors.push_back(thrown);
    errors = output.errors;
    if (!graph_.model && errors.empty())
      throw DescriptionError(file, 0, "",
                             "not a valid URDF file" + (output.warnings.empty() ? std::string() : ": " + output.warnings.front()));
  }
  // Every link must hang below the root through the joints. parseURDF accepts joint loops that
  // are disconnected from the root (e.g. a joint whose parent and child are the same link); the
  // walk below would silently drop those links and joints (fuzz finding,
  // tests/data/fuzz/urdf/joint_with_itself_as_parent.urdf).
  if (graph_.model && graph_.model->getRoot()) {
    std::set<std::string> reached;
    std::vector<urdf::LinkConstSharedPtr> open{graph_.model->getRoot()};
    while (!open.empty()) {
      urdf::LinkConstSharedPtr link = open.back();
      open.pop_back();
      if (!link || !reached.insert(link->name).second) continue;
      for (const auto& child : link->child_links) open.push_back(child);
    }
    for (const auto& [name, link] : graph_.model->links_) {
      if (reached.count(name)) continue;
      throw DescriptionError(file, element_line(text, "link", name), "link '" + name + "'",
                             "not connected to the root link '" + graph_.model->getRoot()->name +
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
      throw DescriptionError(file, element_line(text, named->tag, named->name), field, reason);
    }
    throw DescriptionError(file, 0, "", "not a valid URDF file: " + reason);
  }
}

ParsedUrdf::LinkGraph::~LinkGraph() {
  if (!model) return;
  for (auto& [name, link] : model->links_) {
    if (!link) continue;
    link->child_links.clear();
    link->child_joints.clear();
    link->parent_joint.reset();
  }
}

}  // namespace recoverdyn::urdf_chain
