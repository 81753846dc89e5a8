#include "generator/cli/cli_common.hpp"

#include "generator/description/exact_number.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace recoverdyn::cli {

std::map<std::string, GiNaC::ex> parse_overrides(const std::vector<std::string>& items) {
  std::map<std::string, GiNaC::ex> out;
  for (const auto& group : items) {
    std::stringstream ss(group);
    std::string item;
    while (std::getline(ss, item, ',')) {
      auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError("--set expects name=value, got '" + item + "'");
      std::string name = item.substr(0, eq);
      auto value = parse_exact_number(item.substr(eq + 1));
      if (!value) throw UsageError("--set " + name + ": '" + item.substr(eq + 1) + "' is not a number");
      out[name] = *value;
    }
  }
  return out;
}

void apply_overrides(RobotDescription& robot, const std::map<std::string, GiNaC::ex>& overrides) {
  for (const auto& [name, value] : overrides) {
    if (!robot.symbols.count(name)) {
      std::string known;
      for (const auto& s : robot.symbol_order) known += (known.empty() ? "" : ", ") + s;
      throw UsageError("--set " + name + ": the robot has no symbol '" + name + "' (its symbols: " +
                       (known.empty() ? "none" : known) + ")");
    }
    robot.symbol_defaults[name] = value;
  }
}

std::vector<double> parse_value_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto v = parse_exact_number(item);
    if (!v) throw UsageError(option + ": '" + item + "' is not a number");
    double d = GiNaC::ex_to<GiNaC::numeric>(v->evalf()).to_double();
    if (!std::isfinite(d)) throw UsageError(option + ": '" + item + "' is not finite");
    out.push_back(d);
  }
  return out;
}

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string to_latex(const GiNaC::ex& e) {
  std::ostringstream s;
  s << GiNaC::latex << e;
  return s.str();
}

void write_file_atomically(const std::string& path, const std::string& content) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw UsageError("cannot write " + path);
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw UsageError("error while writing " + path);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw UsageError("cannot move the output into place at " + path);
  }
}

}  // namespace recoverdyn::cli
