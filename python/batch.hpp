// NumPy arguments of the batched kernels and the loop that runs a kernel over them.
//
// A state argument is one state, shape (dof,), or a batch, shape (N, dof). A C-contiguous
// float64 array is read in place (no copy); other real arrays and sequences are converted
// once. Every argument of a call must have the same shape; a wrong dtype or shape, or a NaN
// or infinite entry, raises ValueError naming the argument. The batch is split into contiguous
// ranges over `threads` threads with the GIL released (each thread has its own Eigen
// workspace, the model is shared read-only).
#pragma once

#include "runtime/model/robot_model.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace recoverdyn::python {

namespace py = pybind11;

struct StateArgument {
  py::array array;                // holds the data (the caller's array when no copy was needed)
  const double* data = nullptr;   // rows of `width` values
  bool batched = false;
  py::ssize_t rows = 1;
};

// Reads `value` as a state argument of `width` columns; throws py::value_error naming `name`.
StateArgument state_argument(const py::handle& value, const char* name, int width);
// The common shape of several arguments (the first one's); throws py::value_error when a later
// argument differs.
void require_same_shape(const std::vector<StateArgument>& args, const std::vector<const char*>& names);
// The thread count of a call: `threads` (0 or None: every core), never more than useful for `rows`.
int thread_count(const py::object& threads, py::ssize_t rows);

// An error found inside a kernel loop, raised as ValueError after the threads have joined.
struct StateError {
  std::string message;
};

// Runs body(first, last) over [0, rows) on `threads` threads without the GIL. The first
// exception of any thread is rethrown on the calling thread.
void parallel_rows(py::ssize_t rows, int threads, const std::function<void(py::ssize_t, py::ssize_t)>& body);

// A float64 array of shape (rows, shape...) (or shape alone when not batched).
py::array_t<double> result_array(bool batched, py::ssize_t rows, const std::vector<py::ssize_t>& shape);

}  // namespace recoverdyn::python
