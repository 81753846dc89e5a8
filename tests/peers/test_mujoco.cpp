// recoverdyn vs MuJoCo (recursive CRBA / RNE on an MJCF model built from the same description).
#include <catch2/catch.hpp>

#ifdef RECOVERDYN_HAVE_MUJOCO

#include "tests/peers/support/check_agreement.hpp"
#include "tests/peers/support/mujoco_peer.hpp"

using namespace recoverdyn::peers;

TEST_CASE("MuJoCo: iiwa7_fixed H and C qd + g", "[peers][mujoco]") { check_agreement("iiwa7_fixed", make_mujoco_peer, 101); }

TEST_CASE("MuJoCo: pd1991_fixed_2link H and C qd", "[peers][mujoco]") {
  check_agreement("pd1991_fixed_2link", make_mujoco_peer, 102);
}

TEST_CASE("MuJoCo: iiwa7_free_floating reduced H* and c*", "[peers][mujoco]") {
  check_agreement("iiwa7_free_floating", make_mujoco_peer, 103);
}

TEST_CASE("MuJoCo: pd1991_free_floating (planar, free-joint base) H* and c*", "[peers][mujoco]") {
  check_agreement("pd1991_free_floating", make_mujoco_peer, 104);
}

TEST_CASE("MuJoCo: iiwa7_floating full 13x13 H and bias", "[peers][mujoco]") {
  check_agreement("iiwa7_floating", make_mujoco_peer, 105);
}

TEST_CASE("MuJoCo: a 0.1 mm CM error is detected", "[peers][mujoco][negative]") {
  for (const char* robot : {"iiwa7_fixed", "pd1991_fixed_2link", "pd1991_free_floating"})
    SECTION(robot) { check_disagreement_detected(robot, make_mujoco_peer, 106); }
}

// Kinematic trees (tests/peers/data/peer_tree_*.yaml, the robots of the tree dynamics tests): two
// arms on the base with their own mounts, two fingers on a middle link (one prismatic); the
// peer's bodies nested by parent, its dofs mapped back to recoverdyn's parents-first order.
TEST_CASE("MuJoCo: kinematic trees, fixed in gravity and free-floating, planar and spatial", "[peers][mujoco][tree]") {
  for (const char* robot : {"peer_tree_planar_fixed", "peer_tree_planar_free_floating", "peer_tree_spatial_fixed",
                             "peer_tree_spatial_free_floating"})
    SECTION(robot) { check_agreement(robot, make_mujoco_peer, 107); }
}

TEST_CASE("MuJoCo: a 0.1 mm CM error is detected on a tree", "[peers][mujoco][tree][negative]") {
  for (const char* robot : {"peer_tree_spatial_fixed", "peer_tree_spatial_free_floating"})
    SECTION(robot) { check_disagreement_detected(robot, make_mujoco_peer, 108); }
}

#else

TEST_CASE("MuJoCo cross-validation", "[peers][mujoco]") {
  WARN("SKIPPED: MuJoCo not found (install libmujoco-dev, scripts/install-deps.sh); no MuJoCo comparison ran");
}

#endif
