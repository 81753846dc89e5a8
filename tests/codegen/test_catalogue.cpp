// The one kernel catalogue (runtime/model/kernel_catalogue.def) against what the committed
// generated/ code and the runtime table hold: every catalogue kernel a robot has is declared in
// its header with the catalogue's signature at that robot's sizes, the header declares nothing
// the catalogue lacks, and every runtime-table field (and failure-recovery entry) is filled for
// every built-in robot that has the kernel, and only then. Parameters travel with the table.
#include "generated/registry.hpp"
#include "generator/codegen/catalogue.hpp"
#include "runtime/model/robot_model.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

using namespace recoverdyn;

std::string read_header(const std::string& robot) {
  std::ifstream in(std::string(RECOVERDYN_SOURCE_DIR) + "/generated/" + robot + "/" + robot + ".hpp");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  return text.substr(0, text.find("// std::array overloads."));  // the declarations only
}

// Kernel table fields by catalogue name: filled or not.
std::vector<std::pair<std::string, bool>> table_fields(const runtime::KernelTable& t) {
  std::vector<std::pair<std::string, bool>> fields;
#define RECOVERDYN_FIELD_table(name) fields.emplace_back(#name, t.name != nullptr);
#define RECOVERDYN_FIELD_header(name)
#define RECOVERDYN_KERNEL(scope, name, result, arguments, doc) RECOVERDYN_FIELD_##scope(name)
#define RECOVERDYN_PAIR_KERNEL(scope, name, joint_word, result, arguments, doc)
#include "runtime/model/kernel_catalogue.def"
#undef RECOVERDYN_KERNEL
#undef RECOVERDYN_PAIR_KERNEL
#undef RECOVERDYN_FIELD_table
  return fields;
}
std::vector<std::pair<std::string, bool>> recovery_fields(const runtime::RecoveryKernels& r) {
  std::vector<std::pair<std::string, bool>> fields;
#define RECOVERDYN_FIELD_table(name) fields.emplace_back(#name, r.name != nullptr);
#define RECOVERDYN_KERNEL(scope, name, result, arguments, doc)
#define RECOVERDYN_PAIR_KERNEL(scope, name, joint_word, result, arguments, doc) RECOVERDYN_FIELD_##scope(name)
#include "runtime/model/kernel_catalogue.def"
#undef RECOVERDYN_KERNEL
#undef RECOVERDYN_PAIR_KERNEL
#undef RECOVERDYN_FIELD_table
#undef RECOVERDYN_FIELD_header
  return fields;
}

codegen::RobotSizes sizes_of(const runtime::KernelTable& t) {
  codegen::RobotSizes s;
  s.dof = t.dof;
  s.link_count = t.link_count;
  s.base_angular = t.base_twist_dim == 6 ? 3 : t.base_twist_dim == 3 ? 1 : 0;
  s.base_linear = t.base_twist_dim - s.base_angular;
  s.motors = t.motor_count;
  return s;
}

std::vector<codegen::FailurePair> pairs_of(const runtime::KernelTable& t) {
  std::vector<codegen::FailurePair> pairs;
  for (int k = 0; k < t.recovery_count; ++k) {
    const runtime::RecoveryKernels& r = t.recovery[k];
    pairs.push_back({r.failed, r.sacrificed, t.coordinate_names[r.failed], t.coordinate_names[r.sacrificed]});
  }
  return pairs;
}

}  // namespace

TEST_CASE("catalogue, emitted headers and runtime tables agree for every built-in robot", "[codegen][catalogue]") {
  REQUIRE(!generated::builtin_robots().empty());
  for (const runtime::KernelTable* table : generated::builtin_robots()) {
    const std::string robot = table->name;
    INFO("robot " << robot);
    const std::string header = read_header(robot);
    REQUIRE(!header.empty());
    const codegen::RobotSizes sizes = sizes_of(*table);
    const std::vector<codegen::FailurePair> pairs = pairs_of(*table);

    // Every catalogue kernel the header declares has the catalogue's signature; remember which.
    std::set<std::string> declared_by_catalogue;
    auto check = [&](const codegen::KernelSpec& expected) {
      const bool declared = header.find(" " + expected.name + "(") != std::string::npos;
      if (!declared) return false;
      const std::string declaration = expected.return_type + " " + expected.name + "(" +
                                      codegen::declaration_parameters(expected) + ");\n";
      INFO(expected.name);
      CHECK(header.find("\n" + declaration) != std::string::npos);
      declared_by_catalogue.insert(expected.name);
      return true;
    };
    for (const auto& row : codegen::kernel_catalogue()) {
      if (!row.per_pair) {
        const bool declared = check(codegen::catalogue_spec(row.name, sizes));
        if (row.in_table)
          for (const auto& [field, filled] : table_fields(*table))
            if (field == row.name) {
              INFO("table field " << field);
              CHECK(filled == declared);
            }
        continue;
      }
      for (const auto& pair : pairs) CHECK(check(codegen::catalogue_spec(row.name, sizes, &pair)));
    }
    // Nothing is declared that the catalogue does not know.
    const std::regex declaration(R"(\n(void|double|Status) (\w+)\()");
    for (auto it = std::sregex_iterator(header.begin(), header.end(), declaration); it != std::sregex_iterator(); ++it) {
      INFO("declared " << (*it)[2]);
      CHECK(declared_by_catalogue.count((*it)[2]) == 1);
    }
    // Every recovery entry is a coupled pair with its table kernels filled.
    for (int k = 0; k < table->recovery_count; ++k)
      for (const auto& [field, filled] : recovery_fields(table->recovery[k])) {
        INFO("recovery " << k << " field " << field);
        CHECK(filled);
      }
    // The design parameters are Parameters' fields, in order, with their defaults.
    const std::string parameters = header.substr(header.find("struct Parameters {"));
    const std::regex field(R"(\n  double (\w+) = )");
    std::vector<std::string> names;
    for (auto it = std::sregex_iterator(parameters.begin(), parameters.begin() + parameters.find("\n};"), field);
         it != std::sregex_iterator(); ++it)
      names.push_back((*it)[1]);
    REQUIRE(table->parameter_count == static_cast<int>(names.size()));
    for (int k = 0; k < table->parameter_count; ++k) CHECK(table->parameter_names[k] == names[k]);
  }
}

TEST_CASE("a robot model passes its current design parameters to every kernel", "[codegen][catalogue]") {
  const runtime::KernelTable* table = generated::builtin_registry().find("pd1991_fixed_2link");
  REQUIRE(table != nullptr);
  runtime::RobotModel model(*table);
  REQUIRE(!model.parameter_names().empty());
  const runtime::Vector q = (runtime::Vector(2) << 0.3, 0.9).finished();
  const runtime::Matrix H_default = model.mass_matrix(q);
  const runtime::Vector x_default = model.end_effector(q);
  // Same values as the defaults: same results as the kernels' own defaults (p = nullptr).
  runtime::Matrix H_kernel(2, 2);
  table->mass_matrix(q.data(), H_kernel.data(), nullptr);
  CHECK(H_default == H_kernel);
  // A longer second link moves the end effector and changes the inertia.
  const std::vector<std::string>& names = model.parameter_names();
  REQUIRE(std::find(names.begin(), names.end(), "l2") != names.end());
  const double l2 = model.parameter_values()[std::find(names.begin(), names.end(), "l2") - names.begin()];
  model.set_parameter("l2", 2 * l2);
  CHECK((model.end_effector(q) - x_default).norm() > 1e-3);
  CHECK((model.mass_matrix(q) - H_default).norm() > 1e-6);
  CHECK_THROWS_AS(model.set_parameter("no_such_parameter", 1.0), std::invalid_argument);
}

TEST_CASE("the runtime finds the generated eq. (12) kernel of a coupled pair", "[codegen][catalogue]") {
  const runtime::KernelTable* table = generated::builtin_registry().find("pd1991_fixed_2link");
  REQUIRE(table != nullptr);
  runtime::RobotModel model(*table);
  const runtime::RecoveryKernels* kernels = model.recovery_kernel(0, 1);
  REQUIRE(kernels != nullptr);
  CHECK(model.recovery_kernel(0, 0) == nullptr);
  const runtime::Vector q = (runtime::Vector(2) << 0.1, 0.8).finished(), qd = (runtime::Vector(2) << 0.2, -0.1).finished();
  const runtime::Vector z_des = runtime::Vector::Constant(1, 0.6), kp = runtime::Vector::Constant(1, 4.0),
                        kd = runtime::Vector::Constant(1, 4.0);
  runtime::Vector tau;
  REQUIRE(model.failure_recovery_torque(*kernels, q, qd, z_des, kp, kd, 1e-3, tau) == runtime::KernelStatus::ok);
  CHECK(tau[0] == 0.0);
  // Closed loop: the failed joint follows the commanded acceleration (eq. 12 makes it exact).
  const runtime::Vector qdd = *model.forward_dynamics(q, qd, tau);
  CHECK(std::abs(qdd[0] - (4.0 * (0.6 - q[0]) - 4.0 * qd[0])) <= 1e-9);
}
