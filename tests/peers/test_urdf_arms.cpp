// Real public arm URDFs the project does not ship (tests/data/urdf/README.md), read through
// overlays in tests/peers/data: each loads and agrees with MuJoCo and DART, fixed base (H and
// C qd + g with gravity) and free-floating (H* and c*). General joint-origin angles on every
// joint (the Kinova's CAD angles, the iiwa variant) are the cases that used to break numeric
// evaluation on a free-floating base.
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

// The Panda (a prismatic finger) is not here: the peer models are built for revolute joints
// only (tests/peers/support); it is read and evaluated by tests/inputs.
const char* const kUrdfRobots[] = {"kinova_gen3", "unitree_z1", "talos_left_arm", "kinova_gen3_free_floating",
                                   "iiwa7_free_floating_general_angles"};

}  // namespace

#ifdef RECOVERDYN_HAVE_MUJOCO
TEST_CASE("MuJoCo: real arm URDFs and general joint-origin angles", "[peers][mujoco][urdf]") {
  unsigned seed = 201;
  for (const char* robot : kUrdfRobots) SECTION(robot) { check_agreement(robot, make_mujoco_peer, seed++); }
}
#endif

#ifdef RECOVERDYN_HAVE_DART
TEST_CASE("DART: real arm URDFs and general joint-origin angles", "[peers][dart][urdf]") {
  unsigned seed = 301;
  for (const char* robot : kUrdfRobots) SECTION(robot) { check_agreement(robot, make_dart_peer, seed++); }
}
#endif

#if !defined(RECOVERDYN_HAVE_MUJOCO) && !defined(RECOVERDYN_HAVE_DART)
TEST_CASE("real arm URDFs against the peers", "[peers][urdf]") {
  WARN("SKIPPED: neither MuJoCo nor DART found; the URDF arms were not cross-validated");
}
#endif
