#include "generator/cli/deterministic_process.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/personality.h>
#include <unistd.h>

namespace recoverdyn::cli {

void run_without_address_randomization() {
  const int current = personality(0xffffffff);
  // The environment variable guards against an exec loop where the flag does not stick.
  if (current == -1 || (current & ADDR_NO_RANDOMIZE) || std::getenv("RECOVERDYN_GENERATE_REEXEC")) return;
  if (personality(static_cast<unsigned long>(current) | ADDR_NO_RANDOMIZE) == -1) return;
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
  std::vector<std::string> args;
  for (std::size_t at = 0; at < all.size();) {
    std::size_t end = all.find('\0', at);
    if (end == std::string::npos) end = all.size();
    args.push_back(all.substr(at, end - at));
    at = end + 1;
  }
  if (args.empty()) return;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  setenv("RECOVERDYN_GENERATE_REEXEC", "1", 1);
  execv("/proc/self/exe", argv.data());  // returns only on failure: carry on randomized
}

}  // namespace recoverdyn::cli
