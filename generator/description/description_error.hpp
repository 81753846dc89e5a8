// Errors in user input (robot descriptions, command-line values): they carry the file, line and
// field so that the CLI can print "file:line: field: reason" and exit with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace recoverdyn {

class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(std::string file, int line, std::string field, std::string reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

}  // namespace recoverdyn
