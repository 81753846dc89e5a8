// The base of every error in user input (robot descriptions, scenarios, command-line values).
// The CLI chooses its exit status by type: an InputError is the user's to fix (status 2), any
// other exception is a bug (status 1, "internal error"). Each layer derives its own type
// (DescriptionError, ScenarioError, UsageError, ...) so that callers can tell them apart.
//
// Located errors read "file:line: field: reason"; `line` 0 means the position is unknown and
// `field` may be empty. Errors without a location (a command-line value) carry the message alone.
#pragma once

#include <stdexcept>
#include <string>

namespace recoverdyn {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string reason);
  explicit InputError(const std::string& message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string field_;
  std::string reason_;
};

// "file:line: field: reason", with "<input>" for an unnamed source and the parts that are unknown
// left out.
std::string located_message(const std::string& file, int line, const std::string& field, const std::string& reason);

}  // namespace recoverdyn
