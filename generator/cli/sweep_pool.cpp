#include "generator/cli/sweep_pool.hpp"

#include "generator/cli/sweep_case.hpp"

#include <fmt/format.h>

#include <condition_variable>
#include <iostream>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace recoverdyn::cli {

SweepProgress::SweepProgress(std::size_t total, std::size_t already_done, bool quiet)
    : total_(total), start_done_(already_done), quiet_(quiet), start_(std::chrono::steady_clock::now()), last_(start_) {}

void SweepProgress::update(std::size_t done) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
  last_ = now;
  shown_ = true;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  const double rate = static_cast<double>(done - start_done_) / seconds;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
  std::cerr << fmt::format("\rsweep: {}/{} cases ({:.1f}%), {:.3g} cases/s, ETA {:.0f} s   ", done, total_,
                           100.0 * static_cast<double>(done) / static_cast<double>(total_ ? total_ : 1), rate, eta)
            << std::flush;
}

void SweepProgress::finish(std::size_t done) {
  if (!shown_) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::cerr << fmt::format("\rsweep: {}/{} cases in {:.1f} s ({:.3g} cases/s)               \n", done, total_, seconds,
                           static_cast<double>(done - start_done_) / seconds);
}

unsigned default_thread_count() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? n : 1;
}

void run_case_pool(const SweepSpec& spec, ExactVerdicts& verdicts, unsigned threads,
                   const std::function<std::size_t()>& take,
                   const std::function<void(std::size_t, std::string)>& deliver,
                   const std::function<bool()>& service) {
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<std::pair<std::size_t, std::string>> done;
  unsigned running = threads;
  auto work = [&] {
    for (std::size_t index = take(); index != none; index = take()) {
      std::string row;
      try {
        row = run_sweep_case(spec, verdicts, index);
      } catch (...) {
        // run_sweep_case turns every std::exception into a row; anything else still ends the
        // worker, never the sweep's order: the row is reported empty.
        row = std::to_string(index) + ",\n";
      }
      std::lock_guard<std::mutex> lock(mutex);
      done.emplace_back(index, std::move(row));
      ready.notify_one();
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    ready.notify_one();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
  for (;;) {
    std::vector<std::pair<std::size_t, std::string>> batch;
    bool finished = false;
    {
      std::unique_lock<std::mutex> lock(mutex);
      ready.wait_for(lock, std::chrono::milliseconds(service ? 2 : 250), [&] { return !done.empty() || running == 0; });
      batch.swap(done);
      finished = running == 0 && batch.empty();
    }
    for (auto& [index, row] : batch) deliver(index, std::move(row));
    const bool service_busy = service && service();
    if (finished && !service_busy) break;
  }
  for (auto& t : pool) t.join();
}

}  // namespace recoverdyn::cli
