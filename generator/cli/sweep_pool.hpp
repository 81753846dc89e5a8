// Running a sweep's cases on this process's cores: a pool of std::threads taking the next case
// index from one atomic counter (dynamic scheduling: cases of very different lengths balance by
// themselves) and handing finished rows to the calling thread, which alone writes them, in case
// order (sweep_output.hpp). Progress with rate and ETA goes to stderr.
#pragma once

#include "generator/cli/sweep_output.hpp"
#include "generator/cli/sweep_spec.hpp"
#include "generator/cli/sweep_verdict.hpp"

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace recoverdyn::cli {

// "sweep: 120/1000 cases (12.0%), 41.3 cases/s, ETA 21 s" on stderr, at most 4 times a second
// and only once the sweep has run a second.
class SweepProgress {
 public:
  SweepProgress(std::size_t total, std::size_t already_done, bool quiet);
  void update(std::size_t done);
  void finish(std::size_t done);

 private:
  std::size_t total_, start_done_;
  bool quiet_, shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// Computes the cases from `next` on (until `take` returns none) with `threads` threads and calls
// `deliver` (on the calling thread only) with each finished row, while `service` (may be empty)
// runs on the calling thread between deliveries (the MPI rank 0 serves other ranks there).
// take(): the next case index to compute, or SIZE_MAX when none is left; called from any thread.
void run_case_pool(const SweepSpec& spec, ExactVerdicts& verdicts, unsigned threads,
                   const std::function<std::size_t()>& take,
                   const std::function<void(std::size_t, std::string)>& deliver,
                   const std::function<bool()>& service = {});

// All cores (std::thread::hardware_concurrency, at least 1).
unsigned default_thread_count();

}  // namespace recoverdyn::cli
