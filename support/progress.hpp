// Progress of long-running work on stderr, so that no command hangs silently: stdout stays the
// command's result (byte for byte the same on every run), stderr says what is being done.
//
//   Progress progress("analyze", total_steps);
//   progress.step("q3: coupling");   // one line per step, once the work has run a few seconds
//   ...
//   progress.finish();               // a closing "done", if anything was printed
//
// Nothing is printed while the work is younger than `quiet_seconds` (short runs stay silent).
// A heartbeat thread also prints "still on <step>" every `heartbeat_seconds` while one step runs
// long (a single expansion or derivation), so even an indivisible step is never silent.
// RECOVERDYN_PROGRESS=never silences it, RECOVERDYN_PROGRESS=always prints from the first step.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace recoverdyn {

class Progress {
 public:
  // total 0: the number of steps is unknown (lines carry no "k/total").
  Progress(std::string task, std::size_t total, double quiet_seconds = 3.0, double heartbeat_seconds = 10.0);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void step(const std::string& what);  // starts the next step
  void note(const std::string& what);  // a line without starting a step (printed past the quiet time)
  void finish();  // a closing "done" line if anything was printed; idempotent (not called: no line)

  double elapsed() const;

 private:
  void print_locked(const std::string& line);
  void heartbeat();

  std::string task_;
  std::size_t total_, done_ = 0;
  double quiet_, beat_;
  int mode_;  // 0 never, 1 after the quiet time, 2 always
  bool printed_ = false, stop_ = false;
  std::string current_;
  std::chrono::steady_clock::time_point start_, step_start_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace recoverdyn
