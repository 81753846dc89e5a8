// recoverdyn._core: the compiled half of the Python package recoverdyn (python/recoverdyn/).
// Errors in user input (a description, a scenario: InputError) are ValueError with the CLI's
// "file:line: field: reason" text; a robot library that cannot be loaded is RuntimeError.
#include "python/batch.hpp"
#include "python/robot.hpp"

#include "runtime/model/shared_library_robot.hpp"
#include "support/input_error.hpp"

#include <pybind11/pybind11.h>

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "recoverdyn's kernels, simulator and robot tables (use the package recoverdyn)";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const recoverdyn::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const recoverdyn::runtime::RobotLibraryError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  m.attr("cli_path") = RECOVERDYN_CLI_PATH;
  m.attr("source_dir") = RECOVERDYN_SOURCE_DIR;
  m.def("_noop", [] {}, "does nothing (the bench's reference for the cost of a call)");
  // For the tests: whether a state argument is read in place (no copy) or converted.
  m.def("_reads_in_place", [](py::handle value, int width) {
    return recoverdyn::python::state_argument(value, "q", width).array.ptr() == value.ptr();
  });
  recoverdyn::python::bind_robot(m);
  recoverdyn::python::bind_simulation(m);
  recoverdyn::python::bind_bench(m);
}
