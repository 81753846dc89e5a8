// Orocos KDL as a peer engine (fixed bases only): a KDL::Chain with one Segment per link in the
// kdl_parser layout (the joint's origin and axis in the parent link frame, f_tip = the joint
// placement, so the segment tip frame is the link frame in which the RigidBodyInertia is
// given), ChainDynParam for H (JntToMass), C qd (JntToCoriolis) and g (JntToGravity).
#pragma once

#include "tests/peers/support/peer_engine.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <kdl/chain.hpp>

#include <memory>

namespace recoverdyn::peers {

// The fixed-base robot as a KDL chain in the kdl_parser layout above. Shared by the peer engine
// and the benchmarks.
KDL::Chain make_kdl_chain(const PeerRobot& robot);

std::unique_ptr<PeerEngine> make_kdl_peer(const PeerRobot& robot);

}  // namespace recoverdyn::peers
