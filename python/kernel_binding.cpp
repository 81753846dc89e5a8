// The kernels of recoverdyn._core.Robot on NumPy arrays: each method takes states of shape
// (dof,) or (N, dof) (batch.hpp) and calls the runtime's RobotModel once per state, the batch
// split over threads without the GIL.
#include "python/kernel_runner.hpp"

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>


namespace recoverdyn::python {

using namespace kernels;

void bind_kernels(py::class_<Robot, std::shared_ptr<Robot>>& robot) {
  const auto q = py::arg("q"), qd = py::arg("qd");
  const auto threads = py::arg("threads") = py::none();
  // out=: a preallocated C-contiguous float64 array of the result's shape, written in place.
  const auto out = py::arg("out") = py::none();
  robot.def(
      "mass_matrix",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        const py::ssize_t n = r.model->dof();
        // RobotModel::mass_matrix is this kernel call into a new matrix; straight into the
        // result instead (the batch's cost is then the generated kernel's).
        return run(r, {{"q", q}}, {{n, n}}, {threads, out}, [](const RobotModel& m, State& s) {
          m.table().mass_matrix(s.in[0].data(), s.out[0], parameters(m));
        });
      },
      q, threads, out, "H(q) (paper 1 eq. 1): (dof,) -> (dof, dof), (N, dof) -> (N, dof, dof)");
  robot.def(
      "bias",
      [](const Robot& r, py::handle q, py::handle qd, py::object threads, py::object out) {
        return run(r, {{"q", q}, {"qd", qd}}, {{r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.bias(s.in[0], s.in[1]), s.out[0]); });
      },
      q, qd, threads, out, "C(q, qd) qd");
  robot.def(
      "gravity",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        return run(r, {{"q", q}}, {{r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.gravity(s.in[0]), s.out[0]); });
      },
      q, threads, out, "g(q) (zero without gravity)");
  robot.def(
      "nonlinear_effects",
      [](const Robot& r, py::handle q, py::handle qd, py::object threads, py::object out) {
        return run(r, {{"q", q}, {"qd", qd}}, {{r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.nonlinear_effects(s.in[0], s.in[1]), s.out[0]); });
      },
      q, qd, threads, out, "h = C qd + g (+ spring and damping forces): the inverse dynamics at qdd = 0");
  robot.def(
      "inverse_dynamics",
      [](const Robot& r, py::handle q, py::handle qd, py::handle qdd, py::object threads, py::object out) {
        return run(r, {{"q", q}, {"qd", qd}, {"qdd", qdd}}, {{r.model->dof()}}, {threads, out}, [](const RobotModel& m, State& s) {
          // The table's kernel when it has one, else H qdd + h from the model's fused dynamics.
          if (m.table().inverse_dynamics) {
            m.table().inverse_dynamics(s.in[0].data(), s.in[1].data(), s.in[2].data(), s.out[0], parameters(m));
            return;
          }
          Matrix H;
          Vector h;
          m.dynamics(s.in[0], s.in[1], H, h);
          put(H * s.in[2] + h, s.out[0]);
        });
      },
      q, qd, py::arg("qdd"), threads, out, "tau = H qdd + C qd + g (+ joint forces)");
  robot.def(
      "forward_dynamics",
      [](const Robot& r, py::handle q, py::handle qd, py::handle tau, py::object threads, py::object out) {
        return run(r, {{"q", q}, {"qd", qd}, {"tau", tau}}, {{r.model->dof()}}, {threads, out}, [](const RobotModel& m, State& s) {
          const std::optional<Vector> qdd = m.forward_dynamics(s.in[0], s.in[1], s.in[2]);
          if (!qdd) throw py::value_error("q: H is singular (not numerically positive definite)" + at_row(s));
          put(*qdd, s.out[0]);
        });
      },
      q, qd, py::arg("tau"), threads, out, "qdd = H^-1 (tau - C qd - g); ValueError where H is singular");
  robot.def(
      "spring_force",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        return run(r, {{"q", q}}, {{r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.spring_force(s.in[0]), s.out[0]); });
      },
      q, threads, out, "flexible joints: dV_el/dTheta (paper 2 eq. 16a); zeros when rigid");
  robot.def(
      "damping_force",
      [](const Robot& r, py::handle qd, py::object threads, py::object out) {
        return run(r, {{"qd", qd}}, {{r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.damping_force(s.in[0]), s.out[0]); });
      },
      qd, threads, out, "flexible joints: dD/dTheta_dot (paper 2 eq. 16b); zeros when rigid");
  robot.def("motor_input", [](const Robot& r) { return py::array_t<double>(py::cast(r.model->motor_input())); },
            "flexible joints: N (dof x motor_count), paper 2 eq. (19c)");
  robot.def(
      "kinetic_energy",
      [](const Robot& r, py::handle q, py::handle qd, py::object threads, py::object out) {
        return run(r, {{"q", q}, {"qd", qd}}, {Shape{}}, {threads, out},
                   [](const RobotModel& m, State& s) { *s.out[0] = m.kinetic_energy(s.in[0], s.in[1]); });
      },
      q, qd, threads, out, "T = 1/2 qd^T H qd: a float, or (N,)");
  robot.def(
      "potential_energy",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        return run(r, {{"q", q}}, {Shape{}}, {threads, out},
                   [](const RobotModel& m, State& s) { *s.out[0] = m.potential_energy(s.in[0]); });
      },
      q, threads, out, "V(q) (0 without gravity or springs)");
  robot.def(
      "base_velocity",
      [](const Robot& r, py::handle q, py::handle qd, py::object threads) {
        require(r.model->free_floating(), r, "base_velocity", "has no free-floating base");
        return run(r, {{"q", q}, {"qd", qd}}, {{3}, {3}}, threads, [](const RobotModel& m, State& s) {
          const runtime::BaseVelocity v = m.base_velocity(s.in[0], s.in[1]);
          put(v.angular, s.out[0]);
          put(v.linear, s.out[1]);
        });
      },
      q, qd, threads, "(angular, linear) base twist at zero momentum, base frame; each (3,) or (N, 3)");
  robot.def(
      "end_effector",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        return run(r, {{"q", q}}, {{3}}, {threads, out}, [](const RobotModel& m, State& s) { put(m.end_effector(s.in[0]), s.out[0]); });
      },
      q, threads, out, "end-effector position, base frame (fixed base: world): (3,) or (N, 3)");
  robot.def(
      "link_origins",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        return run(r, {{"q", q}}, {{r.model->link_count(), 3}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.link_origins(s.in[0]), s.out[0]); });
      },
      q, threads, out, "link-frame origins: (link_count, 3) or (N, link_count, 3)");
  robot.def(
      "end_effectors",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        require(r.model->end_effector_count() > 0, r, "end_effectors", "names no end effectors");
        return run(r, {{"q", q}}, {{r.model->end_effector_count(), 3}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.end_effectors(s.in[0]), s.out[0]); });
      },
      q, threads, out, "the named end effectors' positions: (E, 3) or (N, E, 3)");
  robot.def(
      "end_effectors_jacobian",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        require(r.model->end_effector_count() > 0, r, "end_effectors_jacobian", "names no end effectors");
        return run(r, {{"q", q}}, {{3 * r.model->end_effector_count(), r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.end_effectors_jacobian(s.in[0]), s.out[0]); });
      },
      q, threads, out, "stacked linear Jacobians of the named end effectors (base at rest): (3E, dof)");
  robot.def(
      "jacobian",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        require(r.table->end_effector_jacobian != nullptr, r, "jacobian", "has no end_effector_jacobian kernel");
        return run(r, {{"q", q}}, {{3, r.model->dof()}}, {threads, out}, [](const RobotModel& m, State& s) {
          m.table().end_effector_jacobian(s.in[0].data(), s.out[0], parameters(m));
        });
      },
      q, threads, out, "linear Jacobian of the end effector (base at rest): (3, dof) or (N, 3, dof)");
  robot.def(
      "generalized_jacobian",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        require(r.model->free_floating(), r, "generalized_jacobian", "has no free-floating base");
        return run(r, {{"q", q}}, {{3, r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.generalized_jacobian(s.in[0]), s.out[0]); });
      },
      q, threads, out, "free-floating: the generalized Jacobian J* at zero momentum (3, dof)");
  robot.def(
      "end_effectors_generalized_jacobian",
      [](const Robot& r, py::handle q, py::object threads, py::object out) {
        require(r.model->free_floating(), r, "end_effectors_generalized_jacobian", "has no free-floating base");
        require(r.model->end_effector_count() > 0, r, "end_effectors_generalized_jacobian", "names no end effectors");
        return run(r, {{"q", q}}, {{3 * r.model->end_effector_count(), r.model->dof()}}, {threads, out},
                   [](const RobotModel& m, State& s) { put(m.end_effectors_generalized_jacobian(s.in[0]), s.out[0]); });
      },
      q, threads, out, "free-floating: the named end effectors' stacked J* (3E, dof)");
  bind_derivative_kernels(robot);
}

}  // namespace recoverdyn::python
