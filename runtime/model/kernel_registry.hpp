// The robots a runtime knows: kernel tables it is handed (the built-in ones of generated/, a
// test's hand-written tables, later a shared library loaded at run time). The runtime itself
// has no list of robots; the top layer (CLI, tests) fills a registry and passes lookups down.
#pragma once

#include "runtime/model/kernel_table.hpp"

#include <string>
#include <vector>

namespace recoverdyn::runtime {

class KernelRegistry {
 public:
  KernelRegistry() = default;
  explicit KernelRegistry(const std::vector<const KernelTable*>& tables);

  // Throws std::invalid_argument for a table without a name or with the name of one already added.
  void add(const KernelTable& table);
  // nullptr when no robot of that name was added.
  const KernelTable* find(const std::string& name) const;
  const std::vector<const KernelTable*>& all() const { return tables_; }

 private:
  std::vector<const KernelTable*> tables_;
};

}  // namespace recoverdyn::runtime
