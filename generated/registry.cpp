// Placeholder registry (no robot generated yet); `recoverdyn generate --registry` rewrites it.
#include "runtime/model/kernel_table.hpp"

namespace recoverdyn::runtime {

const std::vector<const KernelTable*>& kernel_registry() {
  static const std::vector<const KernelTable*> tables;
  return tables;
}

}  // namespace recoverdyn::runtime
