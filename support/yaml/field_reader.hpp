// Reading a YAML document field by field, for robot descriptions and scenarios alike. Every
// rejection names the file, the line of the offending node (1-based; 0 when the node has no
// position, e.g. one built in code) and the field path ("links[1].joint.axis"), so that the user
// reads "file:line: field: reason". Each reader derives from FieldReader and decides which error
// type it throws (raise()), so description errors and scenario errors stay distinct types.
//
// Keys are read through key_name(): YAML allows complex keys ("? [a, b]: 1", "? {k: v}"), which
// are never a valid field name and are rejected with the enclosing field's name, instead of
// escaping as a yaml-cpp conversion exception (fuzz finding; tests/data/fuzz/*/complex_*).
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

namespace recoverdyn::yaml {

// 1-based line of a node; 0 for an undefined node or one without a position.
int line_of(const YAML::Node& node);
// "where.key", or "key" at the document root (where == "").
std::string field_path(const std::string& where, const std::string& key);

class FieldReader {
 public:
  explicit FieldReader(std::string file) : file_(std::move(file)) {}
  virtual ~FieldReader() = default;
  const std::string& file() const { return file_; }

  // Throws the reader's error type for "file:line: field: reason"; must not return.
  virtual void raise(int line, const std::string& field, const std::string& reason) const = 0;

  // raise(), at the node's line.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& reason) const {
    fail_line(line_of(node), field, reason);
  }
  [[noreturn]] void fail_line(int line, const std::string& field, const std::string& reason) const;

  // The document tree; a syntax error is reported at its line as "not valid YAML: ...".
  YAML::Node parse(const std::string& text) const;
  // A mapping key as text; a sequence, mapping or null key is rejected at `where`.
  std::string key_name(const YAML::Node& key, const std::string& where) const;
  // `map` must be a mapping whose keys are all in `allowed` (the message lists them).
  void check_keys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) const;
  // map[key], which must be present and not null.
  YAML::Node require(const YAML::Node& map, const std::string& where, const std::string& key) const;
  // A scalar as text; `what` says what was expected instead ("expected a text value").
  std::string scalar(const YAML::Node& node, const std::string& field,
                     const std::string& what = "expected a text value") const;
  // true / false (YAML's spellings: yes, on, ...); anything else is rejected.
  bool boolean(const YAML::Node& node, const std::string& field) const;

  // Runs `read`; a yaml-cpp exception escaping it (a subscript of a scalar, a conversion not
  // read through the helpers above) is user input too, reported at its line.
  template <class Read>
  auto guarded(Read read) const -> decltype(read()) {
    try {
      return read();
    } catch (const YAML::Exception& e) {
      fail_line(e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "unexpected value: " + e.msg);
    }
  }

 private:
  std::string file_;
};

}  // namespace recoverdyn::yaml
