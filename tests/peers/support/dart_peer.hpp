// DART as a peer engine, built through its C++ API (Skeleton, FreeJoint base, RevoluteJoints;
// the umbrella header dart/dart.hpp does not compile with Debian's package, so only the
// individual dynamics headers are included). DART's FreeJoint velocity is the body-frame
// spatial velocity, angular part first: [w; v].
#pragma once

#include "tests/peers/support/peer_engine.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <dart/dynamics/Skeleton.hpp>

#include <memory>

namespace recoverdyn::peers {

// The robot as a DART skeleton (a FreeJoint base for moving bases; the child body frame is
// parent * placement * Rot(axis, q)). Shared by the peer engine and the benchmarks.
dart::dynamics::SkeletonPtr make_dart_skeleton(const PeerRobot& robot);

std::unique_ptr<PeerEngine> make_dart_peer(const PeerRobot& robot);

}  // namespace recoverdyn::peers
