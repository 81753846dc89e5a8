// recoverdyn._core._simulate: a scenario file run on the runtime's simulator, the same steps as
// `recoverdyn simulate` (scenario, parameters, controller, simulator) with the samples kept at
// full precision. A robot that is not built in comes from the run-time compilation cache: the
// Python side compiles it (recoverdyn compile) and hands back the library.
#include "python/robot.hpp"

#include "generated/registry.hpp"
#include "runtime/model/shared_library_robot.hpp"
#include "runtime/scenario/scenario.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace recoverdyn::python {

namespace py = pybind11;

void bind_simulation(py::module_& m) {
  m.def(
      "_simulate",
      [](const std::string& path, const std::function<std::string(const std::string&)>& compile_library) {
        auto lookup = [&](const runtime::RobotReference& robot) -> const runtime::KernelTable* {
          // As the CLI: a bare URDF (empty name) is always built from its file.
          if (!robot.name.empty())
            if (const runtime::KernelTable* builtin = generated::builtin_registry().find(robot.name)) return builtin;
          return &runtime::load_robot_library(compile_library(robot.file));
        };
        runtime::Scenario scenario = runtime::load_scenario(path, lookup);
        runtime::RobotModel model(*scenario.kernels);
        runtime::apply_parameters(scenario, model);
        std::unique_ptr<runtime::Controller> controller = runtime::make_controller(scenario, model);
        runtime::SimulationResult result;
        {
          py::gil_scoped_release release;
          runtime::Simulator simulator(model, *controller, scenario.setup);
          result = simulator.run();
        }
        const py::ssize_t rows = static_cast<py::ssize_t>(result.rows.size());
        const py::ssize_t cols = static_cast<py::ssize_t>(result.columns.size());
        py::array_t<double> data({rows, cols});
        double* out = data.mutable_data();
        for (const auto& row : result.rows)
          for (double v : row) *out++ = v;
        py::dict d;
        d["scenario"] = scenario.name;
        d["robot"] = scenario.robot_name;
        d["robot_file"] = scenario.robot_file;
        d["controller"] = controller->description();
        d["columns"] = result.columns;
        d["data"] = data;
        d["completed"] = result.completed;
        d["stop_reason"] = result.stop_reason;
        d["rhs_evaluations"] = result.rhs_evaluations;
        d["steps"] = result.steps;
        d["wall_seconds"] = result.wall_seconds;
        return d;
      },
      py::arg("path"), py::arg("compile_library"));
}

}  // namespace recoverdyn::python
