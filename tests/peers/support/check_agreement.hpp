// One Catch2 check of recoverdyn against one peer on one robot (>= 100 random states).
#pragma once

#include "tests/peers/support/agreement.hpp"

#include <functional>
#include <memory>
#include <string>

namespace recoverdyn::peers {

using PeerFactory = std::function<std::unique_ptr<PeerEngine>(const PeerRobot&)>;

constexpr int states_per_comparison = 100;

// Derives the robot (once per run), builds the peer from the same description, compares, prints
// the measured errors ("peers: ..." on stdout) and CHECKs them against agreement_tolerance.
void check_agreement(const std::string& robot, const PeerFactory& make_peer, unsigned seed);

// Negative control: the same comparison against a peer whose model has link 2's CM moved by
// 0.1 mm must report a disagreement far above the tolerance, so that agreement is not vacuous
// (a harness that compared recoverdyn with itself, or an engine that ignored the data, would pass).
void check_disagreement_detected(const std::string& robot, const PeerFactory& make_peer, unsigned seed);

}  // namespace recoverdyn::peers
