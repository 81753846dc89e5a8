#include "runtime/model/shared_library_robot.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>

namespace recoverdyn::runtime {

const KernelTable& load_robot_library(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, const KernelTable*> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = loaded.find(path); it != loaded.end()) return *it->second;
  // RTLD_LOCAL: robots compiled separately may use the same helper names.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw RobotLibraryError("cannot load robot library " + path + ": " + ::dlerror());
  using Entry = const KernelTable* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(handle, "recoverdyn_kernel_table"));
  if (!entry) throw RobotLibraryError(path + " is not a recoverdyn robot library (no recoverdyn_kernel_table)");
  const KernelTable* table = entry();
  if (!table || !table->name) throw RobotLibraryError(path + ": recoverdyn_kernel_table() returned no robot");
  loaded.emplace(path, table);
  return *table;
}

}  // namespace recoverdyn::runtime
