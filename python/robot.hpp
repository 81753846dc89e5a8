// One robot as the Python module holds it: its kernel table (built in, or a library compiled
// at run time), the runtime's RobotModel over it (the one implementation of every kernel) and
// the description file it came from. Parameter writes take the lock exclusively, kernel calls
// share it, so a batch running without the GIL never sees a half-set parameter.
#pragma once

#include "runtime/model/robot_model.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <shared_mutex>
#include <string>

namespace recoverdyn::python {

struct Robot {
  Robot(const runtime::KernelTable& table, std::string description, bool builtin)
      : table(&table), model(std::make_unique<runtime::RobotModel>(table)), description(std::move(description)),
        builtin(builtin) {}
  const runtime::KernelTable* table;
  std::unique_ptr<runtime::RobotModel> model;
  std::string description;  // the description file ("" when unknown)
  bool builtin;
  mutable std::shared_mutex mutex;
};

void bind_robot(pybind11::module_& m);
void bind_kernels(pybind11::class_<Robot, std::shared_ptr<Robot>>& robot);
void bind_derivative_kernels(pybind11::class_<Robot, std::shared_ptr<Robot>>& robot);
void bind_simulation(pybind11::module_& m);
void bind_bench(pybind11::module_& m);

}  // namespace recoverdyn::python
