#include "generator/codegen/kernel_spec.hpp"

#include "generator/codegen/cpp_writer.hpp"

#include <fmt/format.h>

#include <cctype>

namespace recoverdyn::codegen {

namespace {

bool identifier_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }

// Does the body mention `name` as a whole identifier (not as a member `x.name`)?
bool body_uses(const KernelSpec& k, const std::string& name) {
  const std::string& b = k.body;
  for (std::size_t at = b.find(name); at != std::string::npos; at = b.find(name, at + 1)) {
    bool starts = at == 0 || (!identifier_char(b[at - 1]) && b[at - 1] != '.');
    bool ends = at + name.size() == b.size() || !identifier_char(b[at + name.size()]);
    if (starts && ends) return true;
  }
  return false;
}

std::string parameter_text(const KernelArgument& a, bool with_default, bool name_visible) {
  std::string name = name_visible ? a.name : "/*" + a.name + "*/";
  switch (a.kind) {
    case KernelArgument::Kind::input_array: return "const double* " + name;
    case KernelArgument::Kind::output_array: return "double* " + name;
    case KernelArgument::Kind::scalar: return "double " + name;
    case KernelArgument::Kind::parameters:
      return "const Parameters& " + name + (with_default ? " = Parameters{}" : "");
    case KernelArgument::Kind::threshold:
      return "double " + name + (with_default ? " = default_singular_threshold" : "");
  }
  return name;
}

bool is_array(const KernelArgument& a) {
  return a.kind == KernelArgument::Kind::input_array || a.kind == KernelArgument::Kind::output_array;
}

std::string size_text(const KernelArgument& a) { return std::to_string(a.rows * a.cols); }

std::string documentation(const KernelSpec& k) {
  std::string text = k.doc + "\n";
  for (const auto& a : k.args) {
    if (a.doc.empty()) continue;
    std::string shape = is_array(a) ? (a.cols == 1 ? fmt::format(" [{}]", a.rows) : fmt::format(" [{} x {}]", a.rows, a.cols)) : "";
    text += fmt::format("  {}{}: {}\n", a.name, shape, a.doc);
  }
  text += "Operations: " + k.count.to_string() + "\n";
  return text;
}

}  // namespace

std::string definition_parameters(const KernelSpec& k) {
  std::string out;
  for (const auto& a : k.args) {
    if (!out.empty()) out += ", ";
    out += parameter_text(a, false, body_uses(k, a.name));
  }
  return out;
}

std::string declaration_parameters(const KernelSpec& k) {
  std::string out;
  for (const auto& a : k.args) {
    if (!out.empty()) out += ", ";
    out += parameter_text(a, true, true);
  }
  return out;
}

std::string definition_text(const KernelSpec& k) {
  std::string out = comment_block(k.is_public ? k.name + ": see the header." : documentation(k));
  out += fmt::format("{} {}({}) {{\n{}}}\n", k.return_type, k.name, definition_parameters(k), k.body);
  return out;
}

std::string declaration_text(const KernelSpec& k) {
  return comment_block(documentation(k)) + fmt::format("{} {}({});\n", k.return_type, k.name, declaration_parameters(k));
}

std::string std_array_overload(const KernelSpec& k) {
  std::string params, call;
  for (const auto& a : k.args) {
    if (!params.empty()) params += ", ";
    if (!call.empty()) call += ", ";
    if (a.kind == KernelArgument::Kind::input_array) {
      params += fmt::format("const std::array<double, {}>& {}", size_text(a), a.name);
      call += a.name + ".data()";
    } else if (a.kind == KernelArgument::Kind::output_array) {
      params += fmt::format("std::array<double, {}>& {}", size_text(a), a.name);
      call += a.name + ".data()";
    } else {
      params += parameter_text(a, true, true);
      call += a.name;
    }
  }
  return fmt::format("inline {} {}({}) {{\n  return {}({});\n}}\n", k.return_type, k.name, params, k.name, call);
}

std::string eigen_overload(const KernelSpec& k) {
  std::string params, call;
  for (const auto& a : k.args) {
    if (!params.empty()) params += ", ";
    if (!call.empty()) call += ", ";
    if (is_array(a)) {
      std::string type = a.cols == 1 ? fmt::format("Eigen::Matrix<double, {}, 1>", a.rows)
                                     : fmt::format("Eigen::Matrix<double, {}, {}, Eigen::RowMajor>", a.rows, a.cols);
      params += (a.kind == KernelArgument::Kind::input_array ? "const " + type + "& " : type + "& ") + a.name;
      call += a.name + ".data()";
    } else {
      params += parameter_text(a, true, true);
      call += a.name;
    }
  }
  return fmt::format("inline {} {}({}) {{\n  return {}({});\n}}\n", k.return_type, k.name, params, k.name, call);
}

}  // namespace recoverdyn::codegen
