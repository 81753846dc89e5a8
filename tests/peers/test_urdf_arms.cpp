// Real public arm URDFs the project does not ship (tests/data/urdf/README.md), read through
// overlays in tests/peers/data: each loads and agrees with MuJoCo and DART, fixed base (H and
// C qd + g with gravity) and free-floating (H* and c*). General joint-origin angles on every
// joint (the Kinova's CAD angles, the iiwa variant) are the cases that used to break numeric
// evaluation on a free-floating base. The Panda's finger is a prismatic joint (a MuJoCo slide
// joint, a DART PrismaticJoint), and its hand is merged through a fixed joint at yaw -pi/4.
//
// Each robot is derived once and compared with every peer in the same test case: the derivation
// is what costs here (seconds per arm), the comparisons are milliseconds.
#include <catch2/catch.hpp>

#include "tests/peers/support/check_agreement.hpp"
#ifdef RECOVERDYN_HAVE_MUJOCO
#include "tests/peers/support/mujoco_peer.hpp"
#endif
#ifdef RECOVERDYN_HAVE_DART
#include "tests/peers/support/dart_peer.hpp"
#endif

using namespace recoverdyn::peers;

namespace {

#if defined(RECOVERDYN_HAVE_MUJOCO) || defined(RECOVERDYN_HAVE_DART)
void check_against_peers(const char* robot, unsigned seed) {
#ifdef RECOVERDYN_HAVE_MUJOCO
  check_agreement(robot, make_mujoco_peer, seed);
#endif
#ifdef RECOVERDYN_HAVE_DART
  check_agreement(robot, make_dart_peer, seed + 100);
#endif
}
#endif

}  // namespace

#if defined(RECOVERDYN_HAVE_MUJOCO) || defined(RECOVERDYN_HAVE_DART)
TEST_CASE("real arm URDFs on a fixed base agree with MuJoCo and DART", "[peers][mujoco][dart][urdf]") {
  unsigned seed = 201;
  for (const char* robot : {"kinova_gen3", "unitree_z1", "talos_left_arm", "panda"})
    SECTION(robot) { check_against_peers(robot, seed++); }
}

TEST_CASE("free-floating arms with general joint-origin angles agree with MuJoCo and DART",
          "[peers][mujoco][dart][urdf]") {
  unsigned seed = 211;
  for (const char* robot : {"kinova_gen3_free_floating", "iiwa7_free_floating_general_angles", "panda_free_floating"})
    SECTION(robot) { check_against_peers(robot, seed++); }
}
// A real URDF tree: the Panda with both fingers on its hand (the mimic finger imported as its
// own coordinate, tests/peers/data/panda_fingers.yaml). Baxter's two arms agree as well (overlays
// baxter*.yaml, H <= 3e-12, bias <= 2.3e-11) but take tens of seconds to derive, so they are not
// here; tests/dynamics/urdf_tree_reference_test.cpp checks them against the reference dynamics.
TEST_CASE("a real URDF tree on a fixed base agrees with MuJoCo and DART", "[peers][mujoco][dart][urdf][tree]") {
  check_against_peers("panda_fingers", 221);
}
#else
TEST_CASE("real arm URDFs against the peers", "[peers][urdf]") {
  WARN("SKIPPED: neither MuJoCo nor DART found; the URDF arms were not cross-validated");
}
#endif
