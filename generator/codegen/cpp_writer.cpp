#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace recoverdyn::codegen {

std::string double_literal(double value) {
  if (!std::isfinite(value)) throw std::logic_error("codegen: non-finite constant");
  if (value == 0) return "0.0";
  std::string text = fmt::format("{}", value);  // shortest round-trip representation
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string identifier(const std::string& name) {
  std::string out;
  for (char ch : name) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

std::string comment_block(const std::string& text, const std::string& indent, std::size_t width) {
  std::string out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    // Keep explicit line breaks; wrap long lines at spaces.
    std::string prefix = indent + "// ";
    if (line.empty()) {
      out += indent + "//\n";
      continue;
    }
    std::size_t leading = line.find_first_not_of(' ');
    std::string hanging(leading == std::string::npos ? 0 : leading, ' ');
    std::istringstream words(line);
    std::string word, current = hanging;
    while (words >> word) {
      if (current.size() > hanging.size() && prefix.size() + current.size() + 1 + word.size() > width) {
        out += prefix + current + "\n";
        current = hanging;
      }
      if (current.size() > hanging.size()) current += ' ';
      current += word;
    }
    out += prefix + current + "\n";
  }
  return out;
}

}  // namespace recoverdyn::codegen
