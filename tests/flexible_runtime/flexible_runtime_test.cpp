// Paper 2 runtime: generated flexible-joint kernels against the symbolic model, the feedback
// linearization (45) and its singular set (47), and a closed-loop run of Example 2 (path
// tracking, bounded internal dynamics, momentum conservation, smooth spacecraft attitude rate).
#include "tests/flexible_runtime/support.hpp"
#include "generated/registry.hpp"

#include "generator/analysis/decoupling_matrix.hpp"
#include "generator/description/description_reader.hpp"
#include "generator/dynamics/symbolic_dynamics.hpp"
#include "runtime/control/feedback_linearization_controller.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <complex>
#include <memory>
#include <iostream>
#include <random>
#include <tuple>

using namespace recoverdyn;
using namespace recoverdyn::runtime;

namespace {

double relative_difference(const Matrix& a, const Matrix& b) {
  return (a - b).norm() / std::max(1e-300, std::max(a.norm(), b.norm()));
}

Vector random_state(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

}  // namespace

TEST_CASE("generated flexible-joint kernels agree with the symbolic evaluation", "[flexible][kernels]") {
  for (const std::string name : {"np2015_flexible_planar", "np2015_flexible_planar_rw"}) {
    const KernelTable* generated = recoverdyn::generated::builtin_registry().find(name);
    if (!generated) {
      WARN("no generated kernels for " << name << " in this build");
      continue;
    }
    INFO(name);
    const KernelTable& symbolic =
        testing::symbolic_kernel_table(testing::source_path("robots/" + name + ".yaml"), name == "np2015_flexible_planar" ? 0 : 1);
    RobotModel g(*generated), s(symbolic);
    REQUIRE(g.dof() == s.dof());
    REQUIRE(g.flexible());
    REQUIRE(g.motor_count() == s.motor_count());
    REQUIRE(g.base() == s.base());
    std::mt19937 rng(7);
    const double tol = 1e-10;
    for (int trial = 0; trial < 5; ++trial) {
      const Vector q = random_state(rng, g.dof(), 3.0), qd = random_state(rng, g.dof(), 1.0),
                   tau = random_state(rng, g.dof(), 50.0);
      CHECK(relative_difference(g.mass_matrix(q), s.mass_matrix(q)) < tol);
      CHECK(relative_difference(g.bias(q, qd), s.bias(q, qd)) < tol);
      CHECK(relative_difference(g.spring_force(q), s.spring_force(q)) < tol);
      CHECK(relative_difference(g.damping_force(qd), s.damping_force(qd)) < tol);
      CHECK(relative_difference(g.motor_input(), s.motor_input()) < tol);
      CHECK(std::abs(g.potential_energy(q) - s.potential_energy(q)) <= tol * (1 + std::abs(s.potential_energy(q))));
      // The generated forward dynamics (emitted L D L^T, springs and dampers inside) against
      // H^-1 (tau - b - spring - damping) from the symbolic pieces.
      const Vector expected = s.mass_matrix(q).llt().solve(tau - s.bias(q, qd) - s.spring_force(q) - s.damping_force(qd));
      CHECK(relative_difference(*g.forward_dynamics(q, qd, tau), expected) < 1e-8);
      CHECK((g.end_effector(q) - s.end_effector(q)).norm() < 1e-10);
      CHECK((g.base_cm_from_system_cm(q) - s.base_cm_from_system_cm(q)).norm() < 1e-10);
      if (g.free_floating()) {
        CHECK((g.base_velocity(q, qd).angular - s.base_velocity(q, qd).angular).norm() <
              1e-10 * (1 + s.base_velocity(q, qd).angular.norm()));
        // Emitted J* against central differences of the inertial end-effector position (O(h^2)).
        CHECK(relative_difference(g.generalized_jacobian(q), s.generalized_jacobian(q)) < 1e-7);
      }
    }
  }
}

TEST_CASE("feedback linearization (45) is exact off the singular set and singular on it (47)", "[flexible][control]") {
  const KernelTable& table = testing::flexible_plant("np2015_flexible_planar");
  RobotModel model(table);
  FeedbackLinearizationGains gains;
  gains.kp = Vector::Constant(2, 0.11);
  gains.kd = Vector::Constant(2, 0.7);
  gains.ki = Vector::Constant(2, 0.05);
  JointQuintic motion;
  motion.start = Eigen::Vector2d(0.0, 0.5);
  motion.goal = Eigen::Vector2d(1.7, 1.0);
  motion.profile.duration = 100;
  FeedbackLinearizationController law(model, gains, std::make_shared<QuinticLinkReference>(motion));

  SECTION("closed loop q_dd = q_dd,d + Kp e + Kd e_dot + KI int e (43, 45)") {
    Vector q(4), qd(4), z(2);
    q << 0.3, 0.8, 0.31, 0.79;
    qd << 0.01, -0.02, 0.012, -0.018;
    z << 0.001, -0.002;
    const double t = 30;
    Vector tau;
    REQUIRE(law.compute_with_state(t, q, qd, z, tau).ok);
    CHECK(tau.head(2).norm() == 0.0);  // no torque on the links: only the motors are driven (19c)
    const Vector qdd = *model.forward_dynamics(q, qd, tau);
    Eigen::VectorXd qdes, qddes, qdddes;
    motion.evaluate(t, qdes, qddes, qdddes);
    const Vector e = qdes - q.head(2), e_dot = qddes - qd.head(2);
    const Vector v = qdddes + gains.kp.cwiseProduct(e) + gains.kd.cwiseProduct(e_dot) + gains.ki.cwiseProduct(z);
    CHECK((qdd.head(2) - v).norm() < 1e-9 * (1 + v.norm()));
  }

  SECTION("singular status on a20 cos(q1 + q2) + a21 cos q2 + a22 = 0") {
    RobotDescription robot = read_robot_description(testing::source_path("robots/np2015_flexible_planar.yaml"));
    SymbolicDynamics dynamics = derive_dynamics(robot);
    DecouplingAnalysis analysis = analyze_decoupling(dynamics);
    REQUIRE(analysis.a20_value);
    const double a20 = *analysis.a20_value, a21 = *analysis.a21_value, a22 = *analysis.a22_value;
    int found = 0;
    for (double q2 = -3.0; q2 <= 3.0; q2 += 0.25) {
      const double c = -(a21 * std::cos(q2) + a22) / a20;
      if (std::abs(c) > 1) continue;
      const double q1 = std::acos(c) - q2;  // on the printed singular set (0D2* = 0)
      ++found;
      Vector q(4), qd = Vector::Zero(4), tau;
      q << q1, q2, q1, q2;
      ControlResult status = law.compute(10, q, qd, tau);
      CHECK_FALSE(status.ok);
      CHECK_THAT(status.message, Catch::Contains("singular"));
      // Away from the set the law exists.
      q << q1 + 0.3, q2, q1 + 0.3, q2;
      CHECK(law.compute(10, q, qd, tau).ok);
    }
    CHECK(found > 0);
  }
}

TEST_CASE("Example 2: the end effector tracks the circle, internal dynamics bounded, momentum conserved",
          "[flexible][simulation]") {
  Scenario ex2 = testing::load_flexible_scenario("np2015_ex2_circle");
  // The whole of Example 2: 100 s around the circle and 20 s at rest on its end point.
  RobotModel model(*ex2.kernels);
  auto law = make_controller(ex2, model);
  SimulationResult run = Simulator(model, *law, ex2.setup).run();
  REQUIRE(run.completed);
  const auto t = run.series("t"), ex = run.series("ee_x"), ey = run.series("ee_y"), dx = run.series("ee_x_des"),
             dy = run.series("ee_y_des");
  // The run starts on the path (start_on_path) at rest, so there is no transient: law (45)
  // linearizes q exactly, and the end effector leaves the path only through the rotor
  // momentum the rigid-joint reference ignores (n I_m / 0D* ~ 1e-7 of the links') and the
  // integrator tolerance (1e-7): far below 0.1 mm, our bound for "sub-millimetre".
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); ++i) worst = std::max(worst, std::hypot(ex[i] - dx[i], ey[i] - dy[i]));
  CHECK(worst < 1e-4);
  // It went once around the circle (length 2 pi 1.5 m) and back to its start point.
  double travelled = 0;
  for (std::size_t i = 1; i < t.size(); ++i) travelled += std::hypot(ex[i] - ex[i - 1], ey[i] - ey[i - 1]);
  CHECK(travelled == Approx(2 * M_PI * 1.5).epsilon(1e-3));
  CHECK(std::hypot(ex.back() - ex.front(), ey.back() - ey.front()) < 1e-4);
  // Internal (zero) dynamics: the gear-output angles stay next to their links. The deflection
  // theta_m - q is the spring torque over k (k = 1000 N m/rad): a few 1e-2 rad while the circle
  // is travelled at speed, back to ~0 once the arm is at rest on the end point - bounded, not
  // growing.
  // What the drive transmits, k (theta_m - q) + b (theta_m_dot - q_dot), is the motor torque
  // through the gear, n tau_m, less the rotor's own inertia n^2 I_m theta_m_dd (0.05 kg m^2):
  // the deflection is the physical one for the torques applied (Table 2: n 50, k 1000, b 14.1).
  const double gear = 50, stiffness = 1000, damping = 14.1;
  for (int k = 1; k <= 2; ++k) {
    const std::string j = std::to_string(k);
    const auto q = run.series("q" + j), m = run.series("theta_m" + j), qd = run.series("q" + j + "_dot"),
               md = run.series("theta_m" + j + "_dot"), tau = run.series("motor_torque" + j);
    double deflection = 0, transmitted = 0, mismatch = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      deflection = std::max(deflection, std::abs(m[i] - q[i]));
      transmitted = std::max(transmitted, std::abs(gear * tau[i]));
      // The row at the end of the circle (t = 100 s) holds the commanded torque on one side of
      // its jump there (the quintic profile's third derivative, which law (45) feeds through to
      // tau, jumps to 0 when the arm comes to rest), which side depending on the last bits of t;
      // the spring still carries the torque of before. The balance holds at every other row.
      if (std::abs(t[i] - 100.0) < 1e-6) continue;
      mismatch = std::max(mismatch, std::abs(stiffness * (m[i] - q[i]) + damping * (md[i] - qd[i]) - gear * tau[i]));
    }
    CAPTURE(k, deflection, transmitted, mismatch);
    CHECK(std::isfinite(deflection));
    CHECK(deflection < 0.3);
    CHECK(mismatch < 1e-3 * transmitted);
    CHECK(std::abs(m.back() - q.back()) < 1e-3);  // at rest on the end point
  }
  // Angular momentum about the system CM stays zero (full floating-base model, eq. 10).
  const auto L = run.series("angular_momentum"), scale = run.series("momentum_scale");
  for (std::size_t i = 0; i < L.size(); ++i) CHECK(std::abs(L[i]) <= 1e-10 * scale[i] + 1e-12);
  // Energy: T + V_el - W stays at its start (W includes the damper dissipation), to the
  // integrator's tolerance (1e-7) relative to the largest kinetic energy of the run.
  double energy = 0, kinetic = 0;
  for (double v : run.series("energy_balance")) energy = std::max(energy, std::abs(v));
  for (double v : run.series("kinetic_energy")) kinetic = std::max(kinetic, v);
  WARN("Example 2: max |energy balance| " << energy << " J, max kinetic energy " << kinetic << " J");
  CHECK(energy < 1e-4 * kinetic);

  // Spacecraft attitude rate: no ringing at the joint resonance. The drive resonance of (39b),
  // omega_res = sqrt(k / I_bar) ~ 141 rad/s, and the link-on-spring modes (~1 rad/s) would show in
  // the second differences of the sampled theta0_dot: a smooth rate has
  // |D2 theta0_dot| ~ dt^2 |theta0_dddot|, an oscillation of amplitude a at omega adds ~ (omega dt)^2 a.
  // Compared with Example 1 (motor PID 34, gains 40) over the same 10 s and sample period.
  auto roughness = [](const SimulationResult& r) {
    const auto w = r.series("theta0_dot");
    double d2 = 0, peak = 0;
    for (std::size_t i = 1; i + 1 < w.size(); ++i) d2 = std::max(d2, std::abs(w[i + 1] - 2 * w[i] + w[i - 1]));
    for (double v : w) peak = std::max(peak, std::abs(v));
    return d2 / peak;
  };
  Scenario ex1 = testing::load_flexible_scenario("np2015_ex1_pid");
  ex1.setup.duration = 10;
  ex1.setup.output_period = ex2.setup.output_period;
  RobotModel model1(*ex1.kernels);
  auto pid = make_controller(ex1, model1);
  SimulationResult run1 = Simulator(model1, *pid, ex1.setup).run();
  REQUIRE(run1.completed);
  const double rough_fl = roughness(run), rough_pid = roughness(run1);
  WARN("max |D2 theta0_dot| / max |theta0_dot| (dt = " << ex2.setup.output_period << " s): Example 2 (45) " << rough_fl
                                                       << ", Example 1 (PID) " << rough_pid);
  CHECK(rough_fl < 1e-3);
}

namespace {

// Joint-resonance frequencies of the flexible arm from the model: the links on their torsion
// springs with the rotors held (under the motor PID (34) the rotor side is damped at
// n^2 Kd / (n^2 I_m) ~ 1.7e5 1/s, so at link frequencies it is a clamp), i.e. the generalized
// eigenvalues omega^2 of K_qq phi = omega^2 H_qq phi with H_qq the link block of the
// free-floating H* (eq. 23) and K_qq the link block of the spring stiffness d(dV_el/dTheta)/dTheta
// (eq. 16a; V_el is quadratic, so the stiffness is exact from unit probes).
Eigen::VectorXd joint_resonances(const RobotModel& model, const Vector& q) {
  const int n = model.dof(), links = model.motor_count(), first = model.first_link_coordinate();
  Matrix K(n, n);
  const Vector f0 = model.spring_force(Vector::Zero(n));
  for (int j = 0; j < n; ++j) K.col(j) = model.spring_force(Vector::Unit(n, j)) - f0;
  const Matrix Kqq = K.block(first, first, links, links), Hqq = model.mass_matrix(q).block(first, first, links, links);
  Eigen::GeneralizedSelfAdjointEigenSolver<Matrix> modes(Kqq, Hqq);
  return modes.eigenvalues().cwiseSqrt();
}

// Amplitude of the component of sin/cos(omega t) in a sampled signal after removing a cubic trend
// (the 100 s manoeuvre itself), Hann-windowed: a single-bin DFT (Goertzel) at omega.
double tone_amplitude(const std::vector<double>& t, const std::vector<double>& x, double omega, int degree) {
  const Eigen::Index m = static_cast<Eigen::Index>(t.size());
  const double t0 = t.front(), span = t.back() - t.front();
  Eigen::MatrixXd basis(m, degree + 1);
  Eigen::VectorXd y(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const double u = 2 * (t[static_cast<std::size_t>(i)] - t0) / span - 1;
    basis(i, 0) = 1;  // Chebyshev polynomials T_k(u): a well-conditioned trend basis
    if (degree > 0) basis(i, 1) = u;
    for (int k = 2; k <= degree; ++k) basis(i, k) = 2 * u * basis(i, k - 1) - basis(i, k - 2);
    y[i] = x[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd residual = y - basis * basis.colPivHouseholderQr().solve(y);
  std::complex<double> sum = 0;
  double weights = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double ti = t[static_cast<std::size_t>(i)];
    const double w = 0.5 * (1 - std::cos(2 * M_PI * (ti - t0) / span));
    sum += w * residual[i] * std::polar(1.0, -omega * ti);
    weights += w;
  }
  return 2 * std::abs(sum) / weights;
}

}  // namespace

TEST_CASE("spacecraft attitude rate: Example 1 (PID 34) rings at the joint resonance, Example 2 (45) does not",
          "[flexible][simulation][resonance]") {
  // Required: "the spacecraft attitude rate shows no oscillation at the joint resonance
  // (compare with Example 1)". Both runs over the whole 100 s manoeuvre (11 and more periods of the
  // joint modes) with the scenarios' stiff integrators.
  auto run_scenario = [](const std::string& name, double duration) {
    Scenario s = testing::load_flexible_scenario(name);
    s.setup.duration = duration;
    // Tighter than the scenarios' 1e-7 / 1e-9: Example 2's flexible-joint part of theta0_dot is
    // ~1e-7 of the peak rate, which the integrator error must not mask.
    s.setup.stiff.abs_tol = s.setup.stiff.rel_tol = 1e-10;
    auto model = std::make_unique<RobotModel>(*s.kernels);
    auto law = make_controller(s, *model);
    SimulationResult r = Simulator(*model, *law, s.setup).run();
    return std::make_tuple(std::move(r), std::move(model), s.setup.q0);
  };
  const double window = std::getenv("RESONANCE_T") ? std::atof(std::getenv("RESONANCE_T")) : 100;
  auto [pid, pid_model, pid_q0] = run_scenario("np2015_ex1_pid", window);
  auto [fl, fl_model, fl_q0] = run_scenario("np2015_ex2_circle", window);
  REQUIRE(pid.completed);
  REQUIRE(fl.completed);
  // What the flexible joints add to the attitude rate: theta0_dot minus the rate the rigid arm
  // would give the spacecraft moving exactly along the reference q_d(t) (momentum map, eq. 48,
  // with theta_m = q; q_d from the runs' q*_des columns, its rate by central differences of the
  // samples). Its tone at each run's joint resonances, after a degree-8 trend (the tracking lag of
  // the PID is slow), relative to the peak attitude rate.
  auto measure = [](const SimulationResult& r, const RobotModel& model, const Vector& q0) {
    const Eigen::VectorXd omega = joint_resonances(model, q0);
    const auto t = r.series("t"), w = r.series("theta0_dot"), q1 = r.series("q1_des"), q2 = r.series("q2_des");
    std::vector<double> times, added;
    double peak = 0;
    for (double v : w) peak = std::max(peak, std::abs(v));
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      const double dt = t[i + 1] - t[i - 1];
      Vector q(4), qd(4);
      q << q1[i], q2[i], q1[i], q2[i];
      qd << (q1[i + 1] - q1[i - 1]) / dt, (q2[i + 1] - q2[i - 1]) / dt, 0, 0;
      qd.tail(2) = qd.head(2);
      times.push_back(t[i]);
      added.push_back(w[i] - model.base_velocity(q, qd).angular[0]);
    }
    double ringing = 0;
    for (Eigen::Index k = 0; k < omega.size(); ++k) ringing = std::max(ringing, tone_amplitude(times, added, omega[k], 8));
    // Prominence of the upper joint mode: its tone over the larger of the tones at 0.75 and 1.4
    // times its frequency (a resonance stands out of the smooth spectrum of the manoeuvre).
    const double top = omega.maxCoeff();
    const double prominence = tone_amplitude(times, added, top, 8) /
                              std::max(tone_amplitude(times, added, 0.75 * top, 8), tone_amplitude(times, added, 1.4 * top, 8));
    if (std::getenv("RESONANCE_SCAN"))
      for (double om : {0.2, 0.4, 0.55, 0.676, 0.8, 1.0, 1.2, 1.4, 1.58, 1.8, 2.2, 3.0})
        std::cout << "omega " << om << " " << tone_amplitude(times, added, om, 8) / peak << "\n";
    return std::make_tuple(ringing / peak, prominence, omega);
  };
  const auto [ring_pid, prominence_pid, omega_pid] = measure(pid, *pid_model, pid_q0);
  const auto [ring_fl, prominence_fl, omega_fl] = measure(fl, *fl_model, fl_q0);
  WARN("joint resonances (rad/s): Example 1 start " << omega_pid.transpose() << ", Example 2 start " << omega_fl.transpose()
                                                   << "; flexible-joint part of theta0_dot at them / peak |theta0_dot|: "
                                                   << "Example 1 (PID) " << ring_pid << ", Example 2 (45) " << ring_fl
                                                   << "; prominence of the upper mode: Example 1 " << prominence_pid
                                                   << ", Example 2 " << prominence_fl);
  // The link modes are in the range the paper calls "normal to space systems" (Sec. 3, ~1 Hz and below).
  CHECK(omega_pid.minCoeff() > 0.05);
  CHECK(omega_pid.maxCoeff() < 10);
  // Example 1: the flexible joints add a resonance to the attitude rate, a peak at the upper
  // joint mode (weak in this model: ~1e-6 of the peak rate; the smooth quintic barely excites
  // the modes, which the motor PID damps at zeta ~ 0.1-0.3; measured prominence ~1.6).
  CHECK(prominence_pid > 1.3);
  // Example 2: law (45) makes q follow q_d exactly (46a), so the arm adds nothing at the joint
  // resonances but the rotor momentum (~1e-7): a clear factor below Example 1.
  CHECK(ring_fl < 0.02 * ring_pid);
  CHECK(prominence_fl < prominence_pid);
}
