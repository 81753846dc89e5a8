// The emitted derivative kernels against forward finite differences of the value kernels, in
// one process on the same 16 random states cycled (bench/README.md, "Dynamics derivatives"):
//   id/<robot>/kernel        inverse_dynamics_derivatives: dtau/dq and dtau/dqd
//   id/<robot>/differences   inverse_dynamics called 2 dof + 1 times (the point, then one step in
//                            each q_k and each qd_k)
//   fd/<robot>/kernel        forward_dynamics_derivatives: dqdd/dq, dqdd/dqd, dqdd/dtau
//   fd/<robot>/differences   forward_dynamics called 3 dof + 1 times (q, qd and tau steps)
// The ratio kernel / differences is the figure of merit (target <= 0.25).
#include "generated/registry.hpp"
#include "runtime/model/kernel_table.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using recoverdyn::runtime::KernelTable;

constexpr int state_count = 16;

struct States {
  int n = 0;
  std::vector<std::vector<double>> q, qd, qdd, tau;
};

const KernelTable& table(const std::string& name) {
  const KernelTable* t = recoverdyn::generated::builtin_registry().find(name);
  if (!t || !t->inverse_dynamics_derivatives || !t->forward_dynamics_derivatives)
    throw std::runtime_error(name + ": no derivative kernels in generated/");
  return *t;
}

States make_states(const KernelTable& t) {
  States s;
  s.n = t.dof;
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.0, 1.0);
  for (int k = 0; k < state_count; ++k) {
    std::vector<double> q(s.n), qd(s.n), qdd(s.n), tau(s.n);
    for (int i = 0; i < s.n; ++i) {
      q[i] = angle(rng);
      qd[i] = rate(rng);
      qdd[i] = rate(rng);
    }
    t.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data(), nullptr);
    s.q.push_back(q);
    s.qd.push_back(qd);
    s.qdd.push_back(qdd);
    s.tau.push_back(tau);
  }
  return s;
}

void id_kernel(benchmark::State& state, const std::string& robot) {
  const KernelTable& t = table(robot);
  const States s = make_states(t);
  std::vector<double> dq(s.n * s.n), dqd(s.n * s.n);
  int k = 0;
  for (auto _ : state) {
    t.inverse_dynamics_derivatives(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), dq.data(), dqd.data(), nullptr);
    benchmark::DoNotOptimize(dq.data());
    benchmark::DoNotOptimize(dqd.data());
    k = (k + 1) % state_count;
  }
}

// Forward differences: column k = (f(x + h e_k) - f(x)) / h, h = sqrt(eps) (1 + |x_k|).
void id_differences(benchmark::State& state, const std::string& robot) {
  const KernelTable& t = table(robot);
  const States s = make_states(t);
  const int n = s.n;
  std::vector<double> dq(n * n), dqd(n * n), tau0(n), tau(n), x(n);
  int k = 0;
  for (auto _ : state) {
    const double *q = s.q[k].data(), *qd = s.qd[k].data(), *qdd = s.qdd[k].data();
    t.inverse_dynamics(q, qd, qdd, tau0.data(), nullptr);
    for (int which = 0; which < 2; ++which) {
      x.assign(which == 0 ? s.q[k].begin() : s.qd[k].begin(), which == 0 ? s.q[k].end() : s.qd[k].end());
      std::vector<double>& out = which == 0 ? dq : dqd;
      for (int c = 0; c < n; ++c) {
        const double h = 1.5e-8 * (1.0 + std::abs(x[c])), saved = x[c];
        x[c] += h;
        t.inverse_dynamics(which == 0 ? x.data() : q, which == 0 ? qd : x.data(), qdd, tau.data(), nullptr);
        x[c] = saved;
        for (int i = 0; i < n; ++i) out[i * n + c] = (tau[i] - tau0[i]) / h;
      }
    }
    benchmark::DoNotOptimize(dq.data());
    benchmark::DoNotOptimize(dqd.data());
    k = (k + 1) % state_count;
  }
}

void fd_kernel(benchmark::State& state, const std::string& robot) {
  const KernelTable& t = table(robot);
  const States s = make_states(t);
  std::vector<double> dq(s.n * s.n), dqd(s.n * s.n), dtau(s.n * s.n);
  int k = 0;
  for (auto _ : state) {
    t.forward_dynamics_derivatives(s.q[k].data(), s.qd[k].data(), s.tau[k].data(), dq.data(), dqd.data(), dtau.data(),
                                   nullptr);
    benchmark::DoNotOptimize(dq.data());
    benchmark::DoNotOptimize(dtau.data());
    k = (k + 1) % state_count;
  }
}

void fd_differences(benchmark::State& state, const std::string& robot) {
  const KernelTable& t = table(robot);
  const States s = make_states(t);
  const int n = s.n;
  std::vector<double> dq(n * n), dqd(n * n), dtau(n * n), qdd0(n), qdd(n), x(n);
  int k = 0;
  for (auto _ : state) {
    const std::vector<double>* point[3] = {&s.q[k], &s.qd[k], &s.tau[k]};
    std::vector<double>* out[3] = {&dq, &dqd, &dtau};
    t.forward_dynamics(s.q[k].data(), s.qd[k].data(), s.tau[k].data(), qdd0.data(), nullptr);
    for (int which = 0; which < 3; ++which) {
      x = *point[which];
      for (int c = 0; c < n; ++c) {
        const double h = 1.5e-8 * (1.0 + std::abs(x[c])), saved = x[c];
        x[c] += h;
        t.forward_dynamics(which == 0 ? x.data() : s.q[k].data(), which == 1 ? x.data() : s.qd[k].data(),
                           which == 2 ? x.data() : s.tau[k].data(), qdd.data(), nullptr);
        x[c] = saved;
        for (int i = 0; i < n; ++i) (*out[which])[i * n + c] = (qdd[i] - qdd0[i]) / h;
      }
    }
    benchmark::DoNotOptimize(dq.data());
    benchmark::DoNotOptimize(dtau.data());
    k = (k + 1) % state_count;
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* robot : {"iiwa7_fixed", "iiwa7_free_floating"}) {
    const std::string r = robot;
    benchmark::RegisterBenchmark(("id/" + r + "/kernel").c_str(), id_kernel, r);
    benchmark::RegisterBenchmark(("id/" + r + "/differences").c_str(), id_differences, r);
    benchmark::RegisterBenchmark(("fd/" + r + "/kernel").c_str(), fd_kernel, r);
    benchmark::RegisterBenchmark(("fd/" + r + "/differences").c_str(), fd_differences, r);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
