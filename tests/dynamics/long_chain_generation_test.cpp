// Generation of long chains finishes, and the emitted recursions cost what they should: the
// composite rigid body algorithm O(n^2) operations, Newton-Euler O(n). Not timed (bench/scaling.py
// holds the numbers); a generator whose cost grew exponentially with the links (as GiNaC's tree
// walks of the base-frame rotations did) would not finish here.
#include "tests/dynamics/long_chain_support.hpp"

#include "generator/codegen/robot_library.hpp"
#include "generator/description/description_reader.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace recoverdyn;

namespace {

codegen::OperationCount kernel_count(const codegen::GeneratedLibrary& lib, const std::string& name) {
  for (const auto& k : lib.kernels)
    if (k.name == name) return k.count;
  FAIL("no kernel " << name);
  return {};
}

}  // namespace

TEST_CASE("20-link planar chains generate with O(n^2) mass-matrix and O(n) bias operations", "[long][generation]") {
  for (bool free_floating : {false, true}) {
    DYNAMIC_SECTION((free_floating ? "free-floating" : "fixed")) {
      codegen::GenerateOptions dynamics;
      dynamics.kernels = codegen::GenerateOptions::Kernels::dynamics;
      const RobotDescription short_chain = parse_robot_description(testing::planar_chain_yaml(10, free_floating));
      const RobotDescription long_chain = parse_robot_description(testing::planar_chain_yaml(20, free_floating));
      const codegen::GeneratedLibrary a = codegen::generate_robot_library(short_chain, "planar10", dynamics);
      const codegen::GeneratedLibrary b = codegen::generate_robot_library(long_chain, "planar20", dynamics);
      REQUIRE(b.files.size() == 4);
      const std::string mass_matrix = "mass_matrix", bias = "bias";  // H* and C* qd for the free-floating base
      const double h = static_cast<double>(kernel_count(b, mass_matrix).multiplications) /
                       static_cast<double>(kernel_count(a, mass_matrix).multiplications);
      const double c = static_cast<double>(kernel_count(b, bias).multiplications) /
                       static_cast<double>(kernel_count(a, bias).multiplications);
      INFO("twice the links: mass matrix x" << h << ", bias x" << c);
      CHECK(h < 5.0);  // quadratic: x4 (cubic would be x8)
      CHECK(c < 2.6);  // linear: x2 (quadratic would be x4)
    }
  }
}

TEST_CASE("The full library of a 20-link planar chain generates", "[long][generation]") {
  const RobotDescription chain = parse_robot_description(testing::planar_chain_yaml(20, false));
  const codegen::GeneratedLibrary lib = codegen::generate_robot_library(chain, "planar20");
  CHECK(lib.files.size() == 4);
  CHECK(lib.failure_pairs > 0);
}
