// recoverdyn._core.Robot: construction (built-in robots, libraries compiled at run time), its
// coordinates and design parameters; the kernels are bound in kernel_binding.cpp.
#include "python/robot.hpp"

#include "generated/registry.hpp"
#include "runtime/model/shared_library_robot.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <mutex>
#include <yaml-cpp/yaml.h>

namespace recoverdyn::python {

namespace py = pybind11;

namespace {

std::vector<std::string> builtin_names() {
  std::vector<std::string> names;
  for (const runtime::KernelTable* t : generated::builtin_robots()) names.push_back(t->name);
  return names;
}

const char* base_name(runtime::BaseKind base) {
  switch (base) {
    case runtime::BaseKind::fixed: return "fixed";
    case runtime::BaseKind::floating: return "floating";
    case runtime::BaseKind::free_floating: return "free_floating";
    case runtime::BaseKind::attitude_controlled: return "attitude_controlled";
  }
  return "fixed";
}

}  // namespace

void bind_robot(py::module_& m) {
  // The `robot:` name of a YAML description or overlay, as the scenario reader finds it (None
  // when the file has none: its reader then reports why when the robot is compiled).
  m.def("_description_name", [](const std::string& path) -> py::object {
    try {
      const YAML::Node node = YAML::LoadFile(path);
      if (node.IsMap() && node["robot"].IsDefined() && node["robot"].IsScalar()) return py::str(node["robot"].Scalar());
    } catch (const YAML::Exception&) {
    }
    return py::none();
  });
  m.def("builtin_robots", &builtin_names, "Names of the robots whose kernels are built into the module (generated/).");
  py::class_<Robot, std::shared_ptr<Robot>> robot(m, "Robot", "A robot's kernels on NumPy arrays (see recoverdyn.load).");
  robot.def_static(
      "_builtin",
      [](const std::string& name, const std::string& description) {
        const runtime::KernelTable* table = generated::builtin_registry().find(name);
        if (!table) return std::shared_ptr<Robot>();
        return std::make_shared<Robot>(*table, description, true);
      },
      py::arg("name"), py::arg("description") = "", "The built-in robot of that name, or None.");
  robot.def_static(
      "_from_library",
      [](const std::string& library, const std::string& description) {
        return std::make_shared<Robot>(runtime::load_robot_library(library), description, false);
      },
      py::arg("library"), py::arg("description") = "", "A robot compiled at run time (a robot cache entry's library).");
  robot.def_property_readonly("name", [](const Robot& r) { return r.model->name(); });
  robot.def_property_readonly("dof", [](const Robot& r) { return r.model->dof(); });
  robot.def_property_readonly("coordinates", [](const Robot& r) { return r.model->coordinate_names(); });
  robot.def_property_readonly("planar", [](const Robot& r) { return r.model->planar(); });
  robot.def_property_readonly("base", [](const Robot& r) { return base_name(r.model->base()); });
  robot.def_property_readonly("link_count", [](const Robot& r) { return r.model->link_count(); });
  robot.def_property_readonly("end_effector_names", [](const Robot& r) { return r.model->end_effector_names(); });
  robot.def_property_readonly("has_gravity", [](const Robot& r) { return r.model->has_gravity(); });
  robot.def_property_readonly("motor_count", [](const Robot& r) { return r.model->motor_count(); });
  robot.def_property_readonly("builtin", [](const Robot& r) { return r.builtin; });
  robot.def_property_readonly("description", [](const Robot& r) { return r.description; });
  robot.def("_parameter_names", [](const Robot& r) { return r.model->parameter_names(); });
  robot.def("_parameter_values", [](const Robot& r) {
    std::vector<double> values;
    {
      // Without the GIL while waiting: a batch that holds the lock needs the GIL to finish.
      py::gil_scoped_release release;
      std::shared_lock<std::shared_mutex> lock(r.mutex);
      values = r.model->parameter_values();
    }
    return values;
  });
  robot.def("_parameter_defaults", [](const Robot& r) {
    std::vector<double> d;
    for (int k = 0; k < r.table->parameter_count; ++k) d.push_back(r.table->parameter_defaults[k]);
    return d;
  });
  robot.def(
      "_set_parameter",
      [](Robot& r, const std::string& name, double value) {
        if (!std::isfinite(value)) throw py::value_error(fmt::format("parameters['{}']: non-finite value {}", name, value));
        py::gil_scoped_release release;
        std::unique_lock<std::shared_mutex> lock(r.mutex);
        r.model->set_parameter(name, value);
      },
      py::arg("name"), py::arg("value"));
  robot.def("__repr__", [](const Robot& r) {
    return fmt::format("<recoverdyn.Robot {} ({} dof, {} base{})>", r.model->name(), r.model->dof(), base_name(r.model->base()),
                       r.builtin ? ", built in" : ", compiled at run time");
  });
  bind_kernels(robot);
}

}  // namespace recoverdyn::python
