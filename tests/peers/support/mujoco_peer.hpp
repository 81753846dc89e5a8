// MuJoCo as a peer engine: the model is written as MJCF from the PeerRobot (bodies nested along
// the chain, hinge joints, explicit <inertial> in principal axes; a <freejoint/> base for moving
// bases), loaded with mj_loadXML from a temporary file.
// MuJoCo's free-joint velocity: world-frame linear velocity of the body origin, then the
// body-frame angular velocity.
#pragma once

#include "tests/peers/support/peer_engine.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <memory>

namespace recoverdyn::peers {

std::string mujoco_mjcf(const PeerRobot& robot);
std::unique_ptr<PeerEngine> make_mujoco_peer(const PeerRobot& robot);

}  // namespace recoverdyn::peers
