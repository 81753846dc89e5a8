#include "runtime/model/kernel_registry.hpp"

#include <stdexcept>

namespace recoverdyn::runtime {

KernelRegistry::KernelRegistry(const std::vector<const KernelTable*>& tables) {
  for (const KernelTable* table : tables) add(*table);
}

void KernelRegistry::add(const KernelTable& table) {
  if (!table.name) throw std::invalid_argument("kernel registry: a kernel table without a robot name");
  if (find(table.name)) throw std::invalid_argument(std::string("kernel registry: robot '") + table.name + "' added twice");
  tables_.push_back(&table);
}

const KernelTable* KernelRegistry::find(const std::string& name) const {
  for (const KernelTable* table : tables_)
    if (name == table->name) return table;
  return nullptr;
}

}  // namespace recoverdyn::runtime
