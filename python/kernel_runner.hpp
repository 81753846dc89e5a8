// The loop every bound kernel shares (kernel_binding.cpp, derivative_binding.cpp): validate the
// state arguments, allocate the outputs, run the kernel per state over the threads.
#pragma once

#include "python/batch.hpp"
#include "python/robot.hpp"

#include <fmt/format.h>

#include <array>
#include <initializer_list>
#include <mutex>
#include <shared_mutex>
#include <utility>

namespace recoverdyn::python::kernels {

using runtime::Matrix;
using runtime::RobotModel;
using runtime::Vector;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// One state's inputs (copied into per-thread vectors: RobotModel takes Eigen vectors) and the
// places its outputs go.
struct State {
  std::array<Vector, 3> in;
  std::array<double*, 4> out{};
  py::ssize_t row = 0;
  bool batched = false;
};

template <class Derived>
void put(const Eigen::DenseBase<Derived>& value, double* out) {
  Eigen::Map<RowMajor>(out, value.rows(), value.cols()) = value;
}

// Where a state's failure is reported: "q: ... at row k" for a batch.
inline std::string at_row(const State& s) { return s.batched ? fmt::format(" at row {}", s.row) : std::string(); }

using Shape = std::vector<py::ssize_t>;

// threads= and out= of a call (a multi-output kernel passes threads alone).
struct CallOptions {
  CallOptions(py::object threads_) : threads(std::move(threads_)) {}  // NOLINT: implicit on purpose
  CallOptions(py::object threads_, py::object out_) : threads(std::move(threads_)), out(std::move(out_)) {}
  py::object threads;
  py::object out = py::none();
};

// out=: the caller's array when it is a writeable C-contiguous float64 array of `shape`.
inline py::array_t<double> output_argument(const py::object& out, const Shape& shape) {
  auto text = [](const std::vector<py::ssize_t>& dims) {
    std::string t = "(";
    for (std::size_t d = 0; d < dims.size(); ++d) t += (d ? ", " : "") + std::to_string(dims[d]);
    return t + (dims.size() == 1 ? ",)" : ")");
  };
  if (!py::isinstance<py::array>(out))
    throw py::value_error(fmt::format("out: expected a float64 array of shape {}", text(shape)));
  py::array a = py::reinterpret_borrow<py::array>(out);
  const std::vector<py::ssize_t> dims(a.shape(), a.shape() + a.ndim());
  if (!a.dtype().is(py::dtype::of<double>()) || !(a.flags() & py::array::c_style) || !a.writeable() || dims != shape)
    throw py::value_error(fmt::format("out: expected a writeable C-contiguous float64 array of shape {}, got dtype {} shape {}",
                                      text(shape), std::string(py::str(a.dtype())), text(dims)));
  return py::reinterpret_borrow<py::array_t<double>>(out);
}

// Runs `kernel(model, state)` over every state of the arguments and returns its outputs
// (one array, or a tuple when there are several; a float for a scalar of one state).
template <class Kernel>
py::object run(const Robot& robot, std::initializer_list<std::pair<const char*, py::handle>> inputs,
               const std::vector<Shape>& shapes, const CallOptions& options, const Kernel& kernel) {
  const int n = robot.model->dof();
  std::vector<StateArgument> args;
  std::vector<const char*> names;
  for (const auto& [name, value] : inputs) {
    args.push_back(state_argument(value, name, n));
    names.push_back(name);
  }
  require_same_shape(args, names);
  const bool batched = args[0].batched;
  const py::ssize_t rows = args[0].rows;
  std::vector<py::array_t<double>> outputs;
  std::vector<double*> data;
  std::vector<py::ssize_t> sizes;
  for (const Shape& shape : shapes) {
    if (!options.out.is_none() && shapes.size() == 1) {
      Shape full = shape;
      if (batched) full.insert(full.begin(), rows);
      outputs.push_back(output_argument(options.out, full));
    } else {
      outputs.push_back(result_array(batched, rows, shape));
    }
    data.push_back(outputs.back().mutable_data());
    py::ssize_t size = 1;
    for (py::ssize_t d : shape) size *= d;
    sizes.push_back(size);
  }
  const int count = thread_count(options.threads, rows);
  std::shared_lock<std::shared_mutex> lock(robot.mutex);
  const RobotModel& model = *robot.model;
  parallel_rows(rows, count, [&](py::ssize_t first, py::ssize_t last) {
    State s;
    s.batched = batched;
    for (std::size_t i = 0; i < args.size(); ++i) s.in[i].resize(n);
    for (py::ssize_t r = first; r < last; ++r) {
      s.row = r;
      for (std::size_t i = 0; i < args.size(); ++i) s.in[i] = Eigen::Map<const Vector>(args[i].data + r * n, n);
      for (std::size_t j = 0; j < data.size(); ++j) s.out[j] = data[j] + r * sizes[j];
      kernel(model, s);
    }
  });
  if (shapes.size() == 1 && shapes[0].empty() && !batched && options.out.is_none()) return py::float_(*data[0]);
  if (outputs.size() == 1) return std::move(outputs[0]);
  py::tuple result(outputs.size());
  for (std::size_t j = 0; j < outputs.size(); ++j) result[j] = std::move(outputs[j]);
  return std::move(result);
}

inline void require(bool condition, const Robot& robot, const char* kernel, const char* what) {
  if (!condition) throw py::value_error(fmt::format("{}: robot '{}' {}", kernel, robot.model->name(), what));
}

inline const double* parameters(const RobotModel& m) {
  return m.parameter_values().empty() ? nullptr : m.parameter_values().data();
}

}  // namespace recoverdyn::python::kernels
