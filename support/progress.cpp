#include "support/progress.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace recoverdyn {

namespace {

int progress_mode() {
  const char* v = std::getenv("RECOVERDYN_PROGRESS");
  if (v == nullptr) return 1;
  if (std::strcmp(v, "never") == 0 || std::strcmp(v, "0") == 0) return 0;
  if (std::strcmp(v, "always") == 0) return 2;
  return 1;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Progress::Progress(std::string task, std::size_t total, double quiet_seconds, double heartbeat_seconds)
    : task_(std::move(task)), total_(total), quiet_(quiet_seconds), beat_(heartbeat_seconds), mode_(progress_mode()),
      start_(std::chrono::steady_clock::now()), step_start_(start_) {
  if (mode_ != 0 && beat_ > 0) thread_ = std::thread([this] { heartbeat(); });
}

Progress::~Progress() {
  // Without finish() (the work threw): stop the heartbeat, claim nothing.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

double Progress::elapsed() const { return seconds_since(start_); }

void Progress::print_locked(const std::string& line) {
  // One fprintf per line: lines of concurrent writers do not interleave within a line.
  std::fprintf(stderr, "[%s %6.1f s] %s\n", task_.c_str(), seconds_since(start_), line.c_str());
  std::fflush(stderr);
  printed_ = true;
}

void Progress::step(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  current_ = what;
  step_start_ = std::chrono::steady_clock::now();
  if (mode_ == 2 || (mode_ == 1 && seconds_since(start_) >= quiet_)) {
    std::string counter = total_ ? std::to_string(done_) + "/" + std::to_string(total_) + " " : std::string();
    print_locked(counter + what);
  }
}

void Progress::note(const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == 2 || (mode_ == 1 && seconds_since(start_) >= quiet_)) print_locked(what);
}

void Progress::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    stop_ = true;
    if (printed_) print_locked("done");
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void Progress::heartbeat() {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto period = std::chrono::duration<double>(beat_);
  while (!stop_) {
    wake_.wait_for(lock, period, [this] { return stop_; });
    if (stop_) break;
    if (seconds_since(step_start_) >= beat_ && (mode_ == 2 || seconds_since(start_) >= quiet_)) {
      print_locked("still on " + (current_.empty() ? std::string("the first step") : current_) + " (" +
                   std::to_string(static_cast<long>(seconds_since(step_start_))) + " s in this step)");
    }
  }
}

}  // namespace recoverdyn
