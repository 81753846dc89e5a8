#include "generator/cli/cli_common.hpp"

#include "generator/description/exact_number.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <vector>
#include <unistd.h>

namespace recoverdyn::cli {

std::map<std::string, GiNaC::ex> parse_overrides(const std::vector<std::string>& items) {
  std::map<std::string, GiNaC::ex> out;
  for (const auto& group : items) {
    std::stringstream ss(group);
    std::string item;
    while (std::getline(ss, item, ',')) {
      auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError("--set expects name=value, got '" + item + "'");
      std::string name = item.substr(0, eq);
      auto value = parse_exact_number(item.substr(eq + 1));
      if (!value) throw UsageError("--set " + name + ": '" + item.substr(eq + 1) + "' is not a number");
      out[name] = *value;
    }
  }
  return out;
}

void apply_overrides(RobotDescription& robot, const std::map<std::string, GiNaC::ex>& overrides) {
  for (const auto& [name, value] : overrides) {
    if (!robot.symbols.count(name)) {
      std::string known;
      for (const auto& s : robot.symbol_order) known += (known.empty() ? "" : ", ") + s;
      throw UsageError("--set " + name + ": the robot has no symbol '" + name + "' (its symbols: " +
                       (known.empty() ? "none" : known) + ")");
    }
    robot.symbol_defaults[name] = value;
  }
}

std::vector<double> parse_value_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    auto v = parse_exact_number(item);
    if (!v) throw UsageError(option + ": '" + item + "' is not a number");
    double d = GiNaC::ex_to<GiNaC::numeric>(v->evalf()).to_double();
    if (!std::isfinite(d)) throw UsageError(option + ": '" + item + "' is not finite");
    out.push_back(d);
  }
  return out;
}

namespace {

// The temporary files write_file(s)_atomically has created and not yet renamed, for the signal
// handler below: an interrupt (SIGINT, SIGTERM, SIGHUP) between creating name.tmp.PID and the
// rename would leave them behind. Fixed buffers and sig_atomic_t counters because the handler may
// only use async-signal-safe calls (unlink, sigaction, raise) and must not touch a std::string that
// the interrupted code may be modifying.
constexpr std::size_t kMaxPendingTemporaries = 16;  // a generated robot has 4 files
char pending_temporaries[kMaxPendingTemporaries][4096];
volatile std::sig_atomic_t pending_count = 0;
const int interrupt_signals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_pending_temporaries_and_reraise(int signal_number) {
  for (std::sig_atomic_t i = 0; i < pending_count; ++i) ::unlink(pending_temporaries[i]);
  // Die of the same signal with its default action, so that the parent sees "killed by SIGINT".
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  ::raise(signal_number);  // pending until the handler returns (the signal is blocked in here)
}

void install_interrupt_cleanup() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    for (int signal_number : interrupt_signals) {
      struct sigaction current {};
      if (::sigaction(signal_number, nullptr, &current) != 0) continue;
      if (current.sa_handler == SIG_IGN) continue;  // e.g. SIGHUP under nohup: stay ignored
      struct sigaction cleanup {};
      cleanup.sa_handler = remove_pending_temporaries_and_reraise;
      sigemptyset(&cleanup.sa_mask);
      for (int other : interrupt_signals) sigaddset(&cleanup.sa_mask, other);  // one cleanup at a time
      ::sigaction(signal_number, &cleanup, nullptr);
    }
  });
}

// Registers temporaries for the lifetime of the guard. Each buffer is filled before the count that
// exposes it is raised (signal fences keep the compiler from reordering them).
class PendingTemporaries {
 public:
  PendingTemporaries() { install_interrupt_cleanup(); }
  void add(const std::string& path) {
    if (pending_count >= static_cast<std::sig_atomic_t>(kMaxPendingTemporaries))
      throw std::logic_error("write_files_atomically: more than 16 files at once");
    if (path.size() >= sizeof pending_temporaries[0]) throw UsageError("path too long: " + path);
    std::memcpy(pending_temporaries[pending_count], path.c_str(), path.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    pending_count = pending_count + 1;
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  ~PendingTemporaries() {
    pending_count = 0;
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  PendingTemporaries(const PendingTemporaries&) = delete;
  PendingTemporaries& operator=(const PendingTemporaries&) = delete;
};

// Blocks the interrupt signals for its lifetime: a signal that arrives meanwhile is delivered
// (and cleans up) when the guard ends.
class InterruptsDeferred {
 public:
  InterruptsDeferred() {
    sigset_t set;
    sigemptyset(&set);
    for (int signal_number : interrupt_signals) sigaddset(&set, signal_number);
    ::sigprocmask(SIG_BLOCK, &set, &previous_);
  }
  ~InterruptsDeferred() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }
  InterruptsDeferred(const InterruptsDeferred&) = delete;
  InterruptsDeferred& operator=(const InterruptsDeferred&) = delete;

 private:
  sigset_t previous_;
};

void write_temporary(const std::string& tmp, const std::string& path, const std::string& content) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw UsageError("cannot write " + path);
  out << content;
  out.flush();
  if (!out) throw UsageError("error while writing " + path);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  write_files_atomically({{path, content}});
}

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  // Every file goes to name.tmp.PID first; only when all are complete are they renamed into
  // place, with the interrupt signals held back, so that the outputs are either all new or all
  // as they were. Temporaries are registered before they exist and released only after the
  // renames: a signal at any point in between unlinks them (unlink of a renamed name: no-op).
  PendingTemporaries pending;
  std::vector<std::string> temporaries;
  auto remove_temporaries = [&] {
    for (const std::string& tmp : temporaries) std::remove(tmp.c_str());
  };
  try {
    for (const auto& [path, content] : files) {
      temporaries.push_back(path + ".tmp." + std::to_string(::getpid()));
      pending.add(temporaries.back());
      write_temporary(temporaries.back(), path, content);
    }
  } catch (...) {
    remove_temporaries();
    throw;
  }
  InterruptsDeferred deferred;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (std::rename(temporaries[i].c_str(), files[i].first.c_str()) != 0) {
      remove_temporaries();
      throw UsageError("cannot move the output into place at " + files[i].first);
    }
  }
}

}  // namespace recoverdyn::cli
