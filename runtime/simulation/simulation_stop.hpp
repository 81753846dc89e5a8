// Thrown from inside the integration (right-hand side, Jacobian) to end a run early; the
// simulator keeps the samples so far and reports the reason. Internal to runtime/simulation.
#pragma once

#include <string>

namespace recoverdyn::runtime {

struct SimulationStop {
  std::string reason;
};

}  // namespace recoverdyn::runtime
