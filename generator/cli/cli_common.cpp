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

std::string to_text(const GiNaC::ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string to_latex(const GiNaC::ex& e) {
  std::ostringstream s;
  s << GiNaC::latex << e;
  return s.str();
}

namespace {

// The temporary file write_file_atomically has open right now, for the signal handler below: an
// interrupt (SIGINT, SIGTERM, SIGHUP) between creating name.tmp.PID and the rename would leave it
// behind. Output files are written one at a time, so one slot is enough. A fixed buffer and a
// sig_atomic_t flag because the handler may only use async-signal-safe calls (unlink, sigaction,
// raise) and must not touch a std::string that the interrupted code may be modifying.
char pending_temporary[4096];
volatile std::sig_atomic_t temporary_pending = 0;
const int interrupt_signals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void remove_pending_temporary_and_reraise(int signal_number) {
  if (temporary_pending) ::unlink(pending_temporary);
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
      cleanup.sa_handler = remove_pending_temporary_and_reraise;
      sigemptyset(&cleanup.sa_mask);
      for (int other : interrupt_signals) sigaddset(&cleanup.sa_mask, other);  // one cleanup at a time
      ::sigaction(signal_number, &cleanup, nullptr);
    }
  });
}

// Registers `path` as the pending temporary for the lifetime of the guard. The buffer is filled
// before the flag is raised (signal fences keep the compiler from reordering them).
class PendingTemporary {
 public:
  explicit PendingTemporary(const std::string& path) {
    install_interrupt_cleanup();
    if (path.size() >= sizeof pending_temporary) return;  // longer than PATH_MAX: open() fails anyway
    std::memcpy(pending_temporary, path.c_str(), path.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst);
    temporary_pending = 1;
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  ~PendingTemporary() {
    temporary_pending = 0;
    std::atomic_signal_fence(std::memory_order_seq_cst);
  }
  PendingTemporary(const PendingTemporary&) = delete;
  PendingTemporary& operator=(const PendingTemporary&) = delete;
};

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // Registered before the file exists and released only after the rename: a signal at any
  // point in between unlinks the temporary (after the rename, unlink of the old name is a no-op).
  PendingTemporary pending(tmp);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw UsageError("cannot write " + path);
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw UsageError("error while writing " + path);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw UsageError("cannot move the output into place at " + path);
  }
}

}  // namespace recoverdyn::cli
