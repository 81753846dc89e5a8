// recoverdyn vs Orocos KDL (ChainDynParam on a KDL::Chain built from the same description;
// KDL chains have fixed bases, so only the fixed-base robots are compared).
#include <catch2/catch.hpp>

#ifdef RECOVERDYN_HAVE_KDL

#include "tests/peers/support/check_agreement.hpp"
#include "tests/peers/support/kdl_peer.hpp"

using namespace recoverdyn::peers;

TEST_CASE("KDL: iiwa7_fixed H and C qd + g", "[peers][kdl]") { check_agreement("iiwa7_fixed", make_kdl_peer, 301); }

TEST_CASE("KDL: pd1991_fixed_2link H and C qd", "[peers][kdl]") {
  check_agreement("pd1991_fixed_2link", make_kdl_peer, 302);
}

TEST_CASE("KDL: a 0.1 mm CM error is detected", "[peers][kdl][negative]") {
  for (const char* robot : {"iiwa7_fixed", "pd1991_fixed_2link"})
    SECTION(robot) { check_disagreement_detected(robot, make_kdl_peer, 303); }
}

#else

TEST_CASE("KDL cross-validation", "[peers][kdl]") {
  WARN("SKIPPED: KDL not found (install liborocos-kdl-dev, scripts/install-deps.sh); no KDL comparison ran");
}

#endif
