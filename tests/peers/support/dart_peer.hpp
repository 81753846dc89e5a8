// DART as a peer engine, built through its C++ API (Skeleton, FreeJoint base, RevoluteJoints;
// the umbrella header dart/dart.hpp does not compile with Debian's package, so only the
// individual dynamics headers are included). DART's FreeJoint velocity is the body-frame
// spatial velocity, angular part first: [w; v].
#pragma once

#include "tests/peers/support/peer_engine.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <memory>

namespace recoverdyn::peers {

std::unique_ptr<PeerEngine> make_dart_peer(const PeerRobot& robot);

}  // namespace recoverdyn::peers
