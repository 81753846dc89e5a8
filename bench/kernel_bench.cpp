// Kernel benchmarks: recoverdyn's generated kernels (generated/<robot>/, through the
// runtime's KernelTable) against MuJoCo, DART and KDL models of the same robot description, at
// the same states, in one process. Names: <kernel>/<robot>/<engine>; bench/report.py turns the
// JSON output into ns/call and ratios to recoverdyn. See bench/README.md.
//
// What is timed, per engine (every call starts from a new state, 16 states cycled):
//   mass_matrix        recoverdyn: mass_matrix (free-floating: the reduced H* of paper 1 eq. A4,
//                      which needs the full H and a Schur complement); peers: joint-space H
//                      (free joint: the full (6+N)^2 H, sparse qM for MuJoCo).
//   bias               recoverdyn: bias (C qd) + gravity (g); peers: their RNEA at zero acceleration.
//   nonlinear_effects  recoverdyn only: the fused C qd + g, one program (compared with the peers' bias).
//   dynamics           recoverdyn only: the fused H and C qd + g at one state (compared with the sum
//                      of the peers' mass_matrix and bias calls).
//   inverse_dynamics   tau = H qdd + C qd + g (recoverdyn free-floating: H* qdd + c* on the
//                      zero-momentum manifold; peers: the full RNEA with the base acceleration).
//   forward_dynamics   qdd for given tau (free-floating: zero base force, joints' accelerations).
// recoverdyn also runs full_mass_matrix for free-floating robots (the quantity the peers compute).
#include "bench/bench_peers.hpp"
#include "generated/registry.hpp"
#include "generator/description/description_reader.hpp"
#include "runtime/model/kernel_table.hpp"
#include "tests/peers/support/peer_robot.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using recoverdyn::runtime::KernelTable;
using namespace recoverdyn;

constexpr int state_count = 16;

// Random states in the engines' own velocity dimension; recoverdyn takes the joint part.
struct States {
  int joints = 0, nv = 0;
  std::vector<std::vector<double>> q, nu, nud, tau;
};

States make_states(int joints, int nv, unsigned seed) {
  States s;
  s.joints = joints;
  s.nv = nv;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.0, 1.0);
  for (int k = 0; k < state_count; ++k) {
    std::vector<double> q(joints), nu(nv), nud(nv), tau(nv);
    for (double& v : q) v = angle(rng);
    for (double& v : nu) v = rate(rng);
    for (double& v : nud) v = rate(rng);
    for (double& v : tau) v = 10 * rate(rng);
    for (int i = 0; i < nv - joints; ++i) tau[i] = 0.0;  // free base: no external base force
    s.q.push_back(q);
    s.nu.push_back(nu);
    s.nud.push_back(nud);
    s.tau.push_back(tau);
  }
  return s;
}

// Pointer to the joint part of an engine-sized vector.
const double* joint_part(const States& s, const std::vector<double>& v) { return v.data() + (s.nv - s.joints); }

struct Robot {
  std::string name;
  const KernelTable* kernels = nullptr;
  peers::PeerRobot peer;
  std::vector<std::unique_ptr<bench::BenchEngine>> engines;
  States states;
};

std::vector<std::unique_ptr<Robot>>& robots() {
  static std::vector<std::unique_ptr<Robot>> all;
  return all;
}

template <class F>
void run_loop(benchmark::State& st, F&& call) {
  int k = 0;
  for (auto _ : st) {
    call(k);
    benchmark::ClobberMemory();
    k = (k + 1) % state_count;
  }
}

void register_recoverdyn(Robot& r) {
  const KernelTable* t = r.kernels;
  const std::string suffix = "/" + r.name + "/recoverdyn";
  const int n = t->dof;
  benchmark::RegisterBenchmark(("mass_matrix" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
    std::vector<double> H(n * n);
    run_loop(st, [&](int k) { t->mass_matrix(r.states.q[k].data(), H.data(), nullptr); benchmark::DoNotOptimize(H.data()); });
  });
  benchmark::RegisterBenchmark(("bias" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
    std::vector<double> b(n), g(n);
    run_loop(st, [&](int k) {
      const double* q = r.states.q[k].data();
      t->bias(q, joint_part(r.states, r.states.nu[k]), b.data(), nullptr);
      if (t->gravity) t->gravity(q, g.data(), nullptr);
      benchmark::DoNotOptimize(b.data());
      benchmark::DoNotOptimize(g.data());
    });
  });
  if (t->nonlinear_effects)
    benchmark::RegisterBenchmark(("nonlinear_effects" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
      std::vector<double> h(n);
      run_loop(st, [&](int k) {
        t->nonlinear_effects(r.states.q[k].data(), joint_part(r.states, r.states.nu[k]), h.data(), nullptr);
        benchmark::DoNotOptimize(h.data());
      });
    });
  if (t->dynamics)
    benchmark::RegisterBenchmark(("dynamics" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
      std::vector<double> H(n * n), h(n);
      run_loop(st, [&](int k) {
        t->dynamics(r.states.q[k].data(), joint_part(r.states, r.states.nu[k]), H.data(), h.data(), nullptr);
        benchmark::DoNotOptimize(H.data());
        benchmark::DoNotOptimize(h.data());
      });
    });
  benchmark::RegisterBenchmark(("inverse_dynamics" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
    std::vector<double> tau(n);
    run_loop(st, [&](int k) {
      t->inverse_dynamics(r.states.q[k].data(), joint_part(r.states, r.states.nu[k]), joint_part(r.states, r.states.nud[k]),
                          tau.data(), nullptr);
      benchmark::DoNotOptimize(tau.data());
    });
  });
  benchmark::RegisterBenchmark(("forward_dynamics" + suffix).c_str(), [&r, t, n](benchmark::State& st) {
    std::vector<double> qdd(n);
    run_loop(st, [&](int k) {
      benchmark::DoNotOptimize(t->forward_dynamics(r.states.q[k].data(), joint_part(r.states, r.states.nu[k]),
                                                   joint_part(r.states, r.states.tau[k]), qdd.data(), nullptr));
      benchmark::DoNotOptimize(qdd.data());
    });
  });
  if (t->full_mass_matrix) {
    const int m = t->base_twist_dim + n;
    benchmark::RegisterBenchmark(("full_mass_matrix" + suffix).c_str(), [&r, t, m](benchmark::State& st) {
      std::vector<double> H(m * m);
      run_loop(st, [&](int k) { t->full_mass_matrix(r.states.q[k].data(), H.data(), nullptr); benchmark::DoNotOptimize(H.data()); });
    });
  }
}

void register_engine(Robot& r, bench::BenchEngine& e) {
  const std::string suffix = "/" + r.name + "/" + e.name();
  const int nv = e.velocity_dim();
  benchmark::RegisterBenchmark(("mass_matrix" + suffix).c_str(), [&r, &e, nv](benchmark::State& st) {
    std::vector<double> H(nv * nv);
    run_loop(st, [&](int k) { e.mass_matrix(r.states.q[k].data(), H.data()); benchmark::DoNotOptimize(H.data()); });
  });
  benchmark::RegisterBenchmark(("bias" + suffix).c_str(), [&r, &e, nv](benchmark::State& st) {
    std::vector<double> b(nv), zero(nv, 0.0);
    run_loop(st, [&](int k) {
      e.inverse_dynamics(r.states.q[k].data(), r.states.nu[k].data(), zero.data(), b.data());
      benchmark::DoNotOptimize(b.data());
    });
  });
  benchmark::RegisterBenchmark(("inverse_dynamics" + suffix).c_str(), [&r, &e, nv](benchmark::State& st) {
    std::vector<double> tau(nv);
    run_loop(st, [&](int k) {
      e.inverse_dynamics(r.states.q[k].data(), r.states.nu[k].data(), r.states.nud[k].data(), tau.data());
      benchmark::DoNotOptimize(tau.data());
    });
  });
  benchmark::RegisterBenchmark(("forward_dynamics" + suffix).c_str(), [&r, &e, nv](benchmark::State& st) {
    std::vector<double> qdd(nv);
    run_loop(st, [&](int k) {
      e.forward_dynamics(r.states.q[k].data(), r.states.nu[k].data(), r.states.tau[k].data(), qdd.data());
      benchmark::DoNotOptimize(qdd.data());
    });
  });
}

// Same model, same numbers: for fixed bases the peers' inverse dynamics must match recoverdyn's
// (up to the drive terms - rotor inertia, friction - that only recoverdyn models). Printed, not
// asserted: the cross-validation tests (tests/peers/) are where agreement is checked.
void report_agreement(Robot& r) {
  if (r.peer.moving_base()) return;
  const int n = r.kernels->dof;
  std::vector<double> tau(n), peer(n);
  r.kernels->inverse_dynamics(r.states.q[0].data(), r.states.nu[0].data(), r.states.nud[0].data(), tau.data(), nullptr);
  for (auto& e : r.engines) {
    e->inverse_dynamics(r.states.q[0].data(), r.states.nu[0].data(), r.states.nud[0].data(), peer.data());
    double worst = 0, scale = 0;
    for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(tau[i] - peer[i])), scale = std::max(scale, std::abs(tau[i]));
    std::fprintf(stderr, "agreement %s %s: max |tau - tau_peer| = %.3g (max |tau| %.3g)\n", r.name.c_str(), e->name().c_str(),
                 worst, scale);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<std::string> names = {"pd1991_free_floating", "iiwa7_fixed", "iiwa7_free_floating", "rx90_general"};
  unsigned seed = 20240607;
  for (const std::string& name : names) {
    auto r = std::make_unique<Robot>();
    r->name = name;
    r->kernels = generated::builtin_registry().find(name);
    if (!r->kernels) {
      std::fprintf(stderr, "no generated kernels for %s\n", name.c_str());
      return 1;
    }
    const RobotDescription description = read_robot_description(std::string(RECOVERDYN_SOURCE_DIR) + "/robots/" + name + ".yaml");
    r->peer = peers::peer_robot_from_description(description);
    r->engines.push_back(bench::make_mujoco_engine(r->peer));
    r->engines.push_back(bench::make_dart_engine(r->peer));
    if (!r->peer.moving_base()) r->engines.push_back(bench::make_kdl_engine(r->peer));
    r->states = make_states(r->peer.joint_count(), r->engines.front()->velocity_dim(), seed++);
    robots().push_back(std::move(r));
  }
  // Interleaved registration (robot by robot, engine by engine) so that all engines of one
  // robot run back to back under the same machine load.
  for (auto& r : robots()) {
    report_agreement(*r);
    register_recoverdyn(*r);
    for (auto& e : r->engines) register_engine(*r, *e);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
