// A sweep over the ranks of an MPI job (sweep_mpi.cpp, built with RECOVERDYN_WITH_MPI; without
// MPI, sweep_mpi_off.cpp says no launch is distributed). Rank 0 hands out chunks of case
// indices on request (dynamic scheduling), computes cases itself on its own threads, and alone
// writes, in case order: the same cases.csv bytes as one process.
#pragma once

#include "generator/cli/sweep_spec.hpp"
#include "generator/cli/sweep_verdict.hpp"

#include <cstdint>
#include <string>

namespace recoverdyn::cli {

struct SweepJob {
  std::string out_dir;
  std::string header;
  std::uint64_t identity = 0;
  bool resume = false;
  unsigned threads = 1;
  bool quiet = false;
};

// True in a build with MPI (`recoverdyn sweep --help` says so).
bool mpi_built();

// True when this process was started by an MPI launcher (mpirun, srun with PMI/PMIx) and the
// binary is built with MPI.
bool distributed_launch();

// Runs the job on every rank; true on the rank that wrote OUT/cases.csv (rank 0). Ranks >= 1
// return false once no case is left.
bool run_distributed_sweep(const SweepSpec& spec, ExactVerdicts& verdicts, const SweepJob& job);

}  // namespace recoverdyn::cli
