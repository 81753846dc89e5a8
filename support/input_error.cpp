#include "support/input_error.hpp"

#include <utility>

namespace recoverdyn {

std::string located_message(const std::string& file, int line, const std::string& field, const std::string& reason) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!field.empty()) out += field + ": ";
  return out + reason;
}

InputError::InputError(std::string file, int line, std::string field, std::string reason)
    : std::runtime_error(located_message(file, line, field, reason)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      reason_(std::move(reason)) {}

InputError::InputError(const std::string& message) : std::runtime_error(message), reason_(message) {}

}  // namespace recoverdyn
