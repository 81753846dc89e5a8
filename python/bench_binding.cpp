// recoverdyn._core._native_seconds: the C++ reference times of bench/python_kernels.py, in the
// same process as the Python calls: `kernel` over the rows of q (and qd, qdd) on one thread.
// mode "table": the generated function through the raw KernelTable into one reused output;
// "batch": the same into an N-state output array (allocated once, as a C++ batch would);
// "model": through RobotModel (what the module calls per state). Seconds for the whole batch,
// best of `repeat`.
#include "python/robot.hpp"

#include <pybind11/numpy.h>

#include <algorithm>
#include <chrono>

namespace recoverdyn::python {

namespace py = pybind11;

namespace {

template <class Body>
double best_seconds(int repeat, const Body& body) {
  double best = 1e300;
  for (int k = 0; k < repeat; ++k) {
    const auto start = std::chrono::steady_clock::now();
    body();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

}  // namespace

void bind_bench(py::module_& m) {
  m.def(
      "_native_seconds",
      [](const Robot& robot, const std::string& kernel, const std::string& mode,
         py::array_t<double, py::array::c_style | py::array::forcecast> states, int repeat) {
        const runtime::RobotModel& model = *robot.model;
        const runtime::KernelTable& table = model.table();
        const int n = model.dof();
        const py::ssize_t rows = states.shape(0);
        if (states.ndim() != 2 || states.shape(1) != 3 * n) throw py::value_error("states: expected (N, 3 dof)");
        const double* x = states.data();
        const double* p = model.parameter_values().empty() ? nullptr : model.parameter_values().data();
        if (mode != "table" && mode != "batch" && mode != "model") throw py::value_error("mode: table, batch or model");
        const bool through_model = mode == "model";
        const py::ssize_t stride = mode == "batch" ? (kernel == "mass_matrix" ? n * n : n) : 0;
        std::vector<double> out(static_cast<std::size_t>(n * n + stride * rows));
        runtime::Vector q(n), qd(n), qdd(n);
        volatile double sink = 0;
        py::gil_scoped_release release;
        if (kernel == "mass_matrix") {
          if (!through_model)
            return best_seconds(repeat, [&] {
              for (py::ssize_t r = 0; r < rows; ++r) table.mass_matrix(x + 3 * n * r, out.data() + stride * r, p);
              sink = sink + out[0];
            });
          return best_seconds(repeat, [&] {
            for (py::ssize_t r = 0; r < rows; ++r) {
              q = Eigen::Map<const runtime::Vector>(x + 3 * n * r, n);
              sink = sink + model.mass_matrix(q)(0, 0);
            }
          });
        }
        if (kernel == "inverse_dynamics" && table.inverse_dynamics) {
          if (!through_model)
            return best_seconds(repeat, [&] {
              for (py::ssize_t r = 0; r < rows; ++r)
                table.inverse_dynamics(x + 3 * n * r, x + 3 * n * r + n, x + 3 * n * r + 2 * n, out.data() + stride * r, p);
              sink = sink + out[0];
            });
          return best_seconds(repeat, [&] {
            for (py::ssize_t r = 0; r < rows; ++r) {
              q = Eigen::Map<const runtime::Vector>(x + 3 * n * r, n);
              qd = Eigen::Map<const runtime::Vector>(x + 3 * n * r + n, n);
              qdd = Eigen::Map<const runtime::Vector>(x + 3 * n * r + 2 * n, n);
              table.inverse_dynamics(q.data(), qd.data(), qdd.data(), out.data(), p);
              sink = sink + out[0];
            }
          });
        }
        throw py::value_error("kernel: mass_matrix or inverse_dynamics (with the table's kernel)");
      },
      py::arg("robot"), py::arg("kernel"), py::arg("mode"), py::arg("states"), py::arg("repeat") = 3);
}

}  // namespace recoverdyn::python
