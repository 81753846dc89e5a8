// recoverdyn vs DART (articulated-body recursions on a Skeleton built from the same description).
#include <catch2/catch.hpp>

#ifdef RECOVERDYN_HAVE_DART

#include "tests/peers/support/check_agreement.hpp"
#include "tests/peers/support/dart_peer.hpp"

using namespace recoverdyn::peers;

TEST_CASE("DART: iiwa7_fixed H and C qd + g", "[peers][dart]") { check_agreement("iiwa7_fixed", make_dart_peer, 201); }

TEST_CASE("DART: pd1991_fixed_2link H and C qd", "[peers][dart]") {
  check_agreement("pd1991_fixed_2link", make_dart_peer, 202);
}

TEST_CASE("DART: iiwa7_free_floating reduced H* and c*", "[peers][dart]") {
  check_agreement("iiwa7_free_floating", make_dart_peer, 203);
}

TEST_CASE("DART: pd1991_free_floating (planar, free-joint base) H* and c*", "[peers][dart]") {
  check_agreement("pd1991_free_floating", make_dart_peer, 204);
}

TEST_CASE("DART: iiwa7_floating full 13x13 H and bias", "[peers][dart]") {
  check_agreement("iiwa7_floating", make_dart_peer, 205);
}

TEST_CASE("DART: a 0.1 mm CM error is detected on every robot", "[peers][dart][negative]") {
  for (const char* robot : {"iiwa7_fixed", "pd1991_fixed_2link", "iiwa7_free_floating", "pd1991_free_floating", "iiwa7_floating"})
    SECTION(robot) { check_disagreement_detected(robot, make_dart_peer, 206); }
}

// Kinematic trees (tests/peers/data/peer_tree_*.yaml, the robots of the tree dynamics tests): two
// arms on the base with their own mounts, two fingers on a middle link (one prismatic); the
// peer's bodies nested by parent, its dofs mapped back to recoverdyn's parents-first order.
TEST_CASE("DART: kinematic trees, fixed in gravity and free-floating, planar and spatial", "[peers][dart][tree]") {
  for (const char* robot : {"peer_tree_planar_fixed", "peer_tree_planar_free_floating", "peer_tree_spatial_fixed",
                             "peer_tree_spatial_free_floating"})
    SECTION(robot) { check_agreement(robot, make_dart_peer, 207); }
}

TEST_CASE("DART: a 0.1 mm CM error is detected on a tree", "[peers][dart][tree][negative]") {
  for (const char* robot : {"peer_tree_spatial_fixed", "peer_tree_spatial_free_floating"})
    SECTION(robot) { check_disagreement_detected(robot, make_dart_peer, 208); }
}

#else

TEST_CASE("DART cross-validation", "[peers][dart]") {
  WARN("SKIPPED: DART not found (install libdart-dev, scripts/install-deps.sh); no DART comparison ran");
}

#endif
