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

void check_disagreement_detected(const std::string& robot, const PeerFactory& make_peer, unsigned seed) {
  const ReferenceRobot& reference = reference_robot(robot);
  PeerRobot perturbed = reference.peer_model();
  perturbed.links.at(1).body.com.y() += 1e-4;  // m
  std::unique_ptr<PeerEngine> peer = make_peer(perturbed);
  const AgreementReport report = compare_with_peer(reference, *peer, 10, seed);
  INFO("perturbed model: " << report.summary());
  // A 0.1 mm CM shift changes H by about m r 1e-4 ~ 1e-5 of its scale; rounding is ~1e-14.
  CHECK(report.mass_matrix_error > 1e3 * agreement_tolerance);
  CHECK(report.bias_error > 1e3 * agreement_tolerance);
}

}  // namespace recoverdyn::peers
