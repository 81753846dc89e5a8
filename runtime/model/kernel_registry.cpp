#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::runtime {

const KernelTable* find_kernels(const std::string& name) {
  for (const KernelTable* table : kernel_registry())
    if (name == table->name) return table;
  return nullptr;
}

}  // namespace recoverdyn::runtime
