// The fused kernels of every built-in robot: `dynamics` gives the same H as mass_matrix and the
// same h = C qd + g (+ spring + damping) as the separate kernels, `nonlinear_effects` equals the
// inverse dynamics at qdd = 0 (eq. 1), and neither costs more operations than the kernels it
// replaces: no kernel is dearer than a superset kernel (the emitted `Operations:` counts).
#include "generated/registry.hpp"
#include "runtime/model/robot_model.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>

namespace {

using namespace recoverdyn;

// Multiplications per public kernel, from the emitted header's `// Operations:` line above each
// declaration.
std::map<std::string, long> multiplications(const std::string& robot) {
  std::ifstream in(std::string(RECOVERDYN_SOURCE_DIR) + "/generated/" + robot + "/" + robot + ".hpp");
  std::map<std::string, long> counts;
  std::string line;
  long pending = -1;
  const std::regex ops(R"(^// Operations: (\d+) mul)"), decl(R"(^\w+ (\w+)\()");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, ops))
      pending = std::stol(m[1]);
    else if (pending >= 0 && std::regex_search(line, m, decl)) {
      counts.emplace(m[1], pending);
      pending = -1;
    }
  }
  return counts;
}

double relative_gap(const runtime::Vector& a, const runtime::Vector& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

}  // namespace

TEST_CASE("fused dynamics kernels agree with the separate kernels and cost no more", "[fused]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), rate(-2.0, 2.0);
  int robots = 0;
  for (const runtime::KernelTable* table : generated::builtin_robots()) {
    if (!table->dynamics) continue;
    INFO("robot " << table->name);
    ++robots;
    REQUIRE(table->nonlinear_effects != nullptr);
    runtime::RobotModel model(*table);
    const int n = model.dof();
    for (int sample = 0; sample < 8; ++sample) {
      runtime::Vector q(n), qd(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
      }
      runtime::Matrix H(n, n);
      runtime::Vector h(n), tau(n);
      table->dynamics(q.data(), qd.data(), H.data(), h.data(), nullptr);
      const runtime::Matrix H_separate = model.mass_matrix(q);
      const runtime::Vector h_separate = model.bias(q, qd) + model.joint_forces(q, qd);
      CHECK((H - H_separate).norm() <= 1e-12 * std::max(1.0, H_separate.norm()));
      CHECK(relative_gap(h, h_separate) <= 1e-12);
      CHECK(relative_gap(model.nonlinear_effects(q, qd), h_separate) <= 1e-12);
      if (table->inverse_dynamics) {
        const runtime::Vector zero = runtime::Vector::Zero(n);
        table->inverse_dynamics(q.data(), qd.data(), zero.data(), tau.data(), nullptr);
        CHECK(relative_gap(h, tau) <= 1e-12);
      }
    }
    const std::map<std::string, long> mul = multiplications(table->name);
    REQUIRE(mul.count("dynamics") == 1);
    REQUIRE(mul.count("nonlinear_effects") == 1);
    long separate = mul.at("mass_matrix") + mul.at("bias");
    for (const char* force : {"gravity", "spring_force", "damping_force"})
      if (mul.count(force)) separate += mul.at(force);
    CHECK(mul.at("dynamics") <= separate);
    CHECK(mul.at("nonlinear_effects") <= separate - mul.at("mass_matrix"));
    if (mul.count("inverse_dynamics")) CHECK(mul.at("nonlinear_effects") <= mul.at("inverse_dynamics"));
    CHECK(mul.at("forward_dynamics") >= mul.at("dynamics"));
  }
  CHECK(robots >= 8);
}
