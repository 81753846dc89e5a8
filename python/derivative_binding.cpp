// The derivative kernels of recoverdyn._core.Robot: the runtime's exact partials of the
// inverse and forward dynamics (RobotModel::inverse_dynamics_derivatives and
// forward_dynamics_derivatives), as dicts of arrays keyed like `evaluate --derivatives`' JSON.
#include "python/kernel_runner.hpp"

#include <pybind11/stl.h>

namespace recoverdyn::python {

using namespace kernels;

namespace {

py::dict named(const py::object& outputs, std::initializer_list<const char*> keys) {
  py::tuple t = outputs.cast<py::tuple>();
  py::dict d;
  std::size_t k = 0;
  for (const char* key : keys) d[key] = t[k++];
  return d;
}

}  // namespace

void bind_derivative_kernels(py::class_<Robot, std::shared_ptr<Robot>>& robot) {
  robot.def(
      "inverse_dynamics_derivatives",
      [](const Robot& r, py::handle q, py::handle qd, py::handle qdd, py::object threads) {
        const py::ssize_t n = r.model->dof();
        return named(run(r, {{"q", q}, {"qd", qd}, {"qdd", qdd}}, {{n}, {n, n}, {n, n}}, threads,
                         [](const RobotModel& m, State& s) {
                           const runtime::InverseDynamicsDerivatives d = m.inverse_dynamics_derivatives(s.in[0], s.in[1], s.in[2]);
                           put(d.tau, s.out[0]);
                           put(d.dtau_dq, s.out[1]);
                           put(d.dtau_dqd, s.out[2]);
                         }),
                     {"tau", "dtau_dq", "dtau_dqd"});
      },
      py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("threads") = py::none(),
      "{'tau', 'dtau_dq', 'dtau_dqd'}: tau = H qdd + h and its partials (dtau/dqdd = mass_matrix)");
  robot.def(
      "forward_dynamics_derivatives",
      [](const Robot& r, py::handle q, py::handle qd, py::handle tau, py::object threads) {
        const py::ssize_t n = r.model->dof();
        return named(run(r, {{"q", q}, {"qd", qd}, {"tau", tau}}, {{n}, {n, n}, {n, n}, {n, n}}, threads,
                         [](const RobotModel& m, State& s) {
                           const std::optional<runtime::ForwardDynamicsDerivatives> d =
                               m.forward_dynamics_derivatives(s.in[0], s.in[1], s.in[2]);
                           if (!d) throw py::value_error("q: H is singular (not numerically positive definite)" + at_row(s));
                           put(d->qdd, s.out[0]);
                           put(d->dqdd_dq, s.out[1]);
                           put(d->dqdd_dqd, s.out[2]);
                           put(d->dqdd_dtau, s.out[3]);
                         }),
                     {"qdd", "dqdd_dq", "dqdd_dqd", "dqdd_dtau"});
      },
      py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("threads") = py::none(),
      "{'qdd', 'dqdd_dq', 'dqdd_dqd', 'dqdd_dtau'}: qdd = FD(q, qd, tau) and its partials");
}

}  // namespace recoverdyn::python
