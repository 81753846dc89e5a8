// Built without MPI (RECOVERDYN_WITH_MPI off, or no MPI found): every sweep runs in this process.
#include "generator/cli/sweep_distributed.hpp"

namespace recoverdyn::cli {

bool mpi_built() { return false; }

bool distributed_launch() { return false; }

bool run_distributed_sweep(const SweepSpec&, ExactVerdicts&, const SweepJob&) { return false; }

}  // namespace recoverdyn::cli
