#include "python/batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <thread>

namespace recoverdyn::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string out = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) out += (d ? ", " : "") + std::to_string(a.shape(d));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

// Batches below this many rows per thread run on fewer threads: starting a thread costs tens
// of microseconds, a kernel call well under one.
constexpr py::ssize_t kRowsPerThread = 256;
// Below this many states a call keeps the GIL: releasing and taking it back costs about as much
// as a kernel call.
constexpr py::ssize_t kRowsWithoutGil = 8;

}  // namespace

StateArgument state_argument(const py::handle& value, const char* name, int width) {
  StateArgument arg;
  py::array a;
  try {
    a = py::array::ensure(value);
  } catch (const py::error_already_set&) {
    a = py::array();
  }
  if (!a) throw py::value_error(fmt::format("{}: expected a float64 array, got {}", name, std::string(py::str(py::type::of(value)))));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(fmt::format("{}: expected a float64 array, got dtype {}", name, std::string(py::str(a.dtype()))));
  if (a.ndim() != 1 && a.ndim() != 2)
    throw py::value_error(fmt::format("{}: expected shape ({},) or (N, {}), got {}", name, width, width, shape_text(a)));
  if (a.shape(a.ndim() - 1) != width)
    throw py::value_error(fmt::format("{}: expected shape ({},) or (N, {}), got {}", name, width, width, shape_text(a)));
  // In place when it already is C-contiguous float64, else one converted copy.
  arg.array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!arg.array) throw py::value_error(fmt::format("{}: cannot be read as float64", name));
  arg.batched = a.ndim() == 2;
  arg.rows = arg.batched ? a.shape(0) : 1;
  arg.data = static_cast<const double*>(arg.array.data());
  const py::ssize_t count = arg.rows * width;
  for (py::ssize_t k = 0; k < count; ++k)
    if (!std::isfinite(arg.data[k])) {
      if (arg.batched)
        throw py::value_error(fmt::format("{}: non-finite value {} at [{}, {}]", name, arg.data[k], k / width, k % width));
      throw py::value_error(fmt::format("{}: non-finite value {} at [{}]", name, arg.data[k], k));
    }
  return arg;
}

void require_same_shape(const std::vector<StateArgument>& args, const std::vector<const char*>& names) {
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i].batched != args[0].batched || args[i].rows != args[0].rows)
      throw py::value_error(fmt::format("{}: expected the shape of {} ({}), got {}", names[i], names[0],
                                        args[0].batched ? fmt::format("{} rows", args[0].rows) : "one state",
                                        args[i].batched ? fmt::format("{} rows", args[i].rows) : "one state"));
  }
}

int thread_count(const py::object& threads, py::ssize_t rows) {
  long requested = 0;
  if (!threads.is_none()) {
    if (!py::isinstance<py::int_>(threads)) throw py::value_error("threads: expected an integer");
    requested = threads.cast<long>();
    if (requested < 0) throw py::value_error(fmt::format("threads: expected 0 (every core) or more, got {}", requested));
  }
  // hardware_concurrency() reads /sys on every call (tens of microseconds): once per process.
  static const long cores = std::max(1u, std::thread::hardware_concurrency());
  if (requested == 0) requested = cores;
  const long useful = static_cast<long>(std::max<py::ssize_t>(1, rows / kRowsPerThread));
  return static_cast<int>(std::min(requested, useful));
}

void parallel_rows(py::ssize_t rows, int threads, const std::function<void(py::ssize_t, py::ssize_t)>& body) {
  if (rows == 0) return;
  if (rows < kRowsWithoutGil) {  // a few states: releasing the GIL would cost more than they do
    body(0, rows);
    return;
  }
  if (threads <= 1) {
    py::gil_scoped_release release;
    body(0, rows);
    return;
  }
  std::exception_ptr first_error;
  std::mutex error_mutex;
  {
    py::gil_scoped_release release;
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
      const py::ssize_t first = rows * t / threads, last = rows * (t + 1) / threads;
      pool.emplace_back([&, first, last] {
        try {
          body(first, last);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!first_error) first_error = std::current_exception();
        }
      });
    }
    for (auto& thread : pool) thread.join();
  }
  if (first_error) std::rethrow_exception(first_error);
}

py::array_t<double> result_array(bool batched, py::ssize_t rows, const std::vector<py::ssize_t>& shape) {
  std::vector<py::ssize_t> full;
  if (batched) full.push_back(rows);
  full.insert(full.end(), shape.begin(), shape.end());
  return py::array_t<double>(full);
}

}  // namespace recoverdyn::python
