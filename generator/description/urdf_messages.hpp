// urdfdom's complaints turned into recoverdyn's errors. urdfdom reports parse errors through
// console_bridge and, for a malformed inertial, origin, axis or limit, may drop the element and
// go on; parse_urdf collects every error it logs and throws a DescriptionError at the line of
// the element the message names, so nothing is silently lost.
#pragma once

#include <urdf_parser/urdf_parser.h>

#include <string>

namespace recoverdyn::urdf_chain {

// 1-based line of the first `<tag name="name"` (either quote) in the text; 0 when not found.
int element_line(const std::string& text, const std::string& tag, const std::string& name);

// urdfdom's model of a URDF text whose every link hangs below the root. Throws DescriptionError
// (the file, the line of the element a message names, the element, urdfdom's reasons).
// urdfdom links hold their children by shared_ptr, so a URDF whose joints form a loop (a link
// that is its own parent, which parseURDF accepts) gives a model that never frees itself
// (LeakSanitizer, urdf fuzzer): the model is held by a member that cuts the parent/child
// pointers when it goes, also when the constructor throws.
class ParsedUrdf {
 public:
  ParsedUrdf(const std::string& text, const std::string& file);
  const urdf::ModelInterface& model() const { return *graph_.model; }

 private:
  struct LinkGraph {
    urdf::ModelInterfaceSharedPtr model;
    LinkGraph() = default;
    ~LinkGraph();
    LinkGraph(const LinkGraph&) = delete;
    LinkGraph& operator=(const LinkGraph&) = delete;
  } graph_;
};

}  // namespace recoverdyn::urdf_chain
