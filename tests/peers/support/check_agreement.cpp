#include "tests/peers/support/check_agreement.hpp"

#include <catch2/catch.hpp>

#include <iostream>

namespace recoverdyn::peers {

void check_agreement(const std::string& robot, const PeerFactory& make_peer, unsigned seed) {
  const ReferenceRobot& reference = reference_robot(robot);
  std::unique_ptr<PeerEngine> peer = make_peer(reference.peer_model());
  const AgreementReport report = compare_with_peer(reference, *peer, states_per_comparison, seed);
  std::cout << "peers: " << report.summary() << std::endl;
  INFO(report.summary());
  CHECK(report.states >= 100);
  CHECK(report.mass_matrix_error < agreement_tolerance);
  CHECK(report.bias_error < agreement_tolerance);
  if (report.momentum_residual >= 0) CHECK(report.momentum_residual < agreement_tolerance);
  if (report.kernel_mass_matrix_error >= 0) {
    CHECK(report.kernel_mass_matrix_error < agreement_tolerance);
    CHECK(report.kernel_bias_error < agreement_tolerance);
  }
}

}  // namespace recoverdyn::peers
