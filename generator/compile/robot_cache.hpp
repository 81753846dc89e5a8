// Robots compiled at run time: a content-addressed cache of shared libraries, one per robot
// description, so that any robot simulates without rebuilding recoverdyn.
//
// An entry's key is the SHA-256 of everything the library depends on: the bytes of the
// description file (and of the URDF an overlay names), the identity of the generator (the bytes
// of the executable or library that holds this code: a rebuilt recoverdyn never reuses a stale
// library), the compiler's `--version` text and the compiler flags. The entry is
//   <cache>/<key>/   NAME.hpp NAME.cpp NAME_eigen.hpp NAME_kernel_table.cpp  the generated library
//                    entry.cpp               extern "C" recoverdyn_kernel_table()
//                    include/runtime/...     the runtime headers the adapter includes
//                    libNAME.so              the compiled robot
//                    build.log               the compiler's output
//                    entry.txt               robot, description, created, compiler, flags
// and is built in a private temporary directory, then renamed into place in one step (a
// concurrent build of the same robot loses the rename and uses the winner's entry), so a reader
// never sees a half-built entry.
//
// The cache directory is $RECOVERDYN_CACHE_DIR, else $XDG_CACHE_HOME/recoverdyn, else
// $HOME/.cache/recoverdyn. The compiler is $CXX, else c++.
#pragma once

#include "runtime/model/kernel_table.hpp"
#include "support/input_error.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace recoverdyn::compile {

// The compiler is missing or rejected the generated code: the message names the build log. An
// input error (exit status 2): the user's environment, not recoverdyn, has to change.
class CompileError : public InputError {
 public:
  using InputError::InputError;
};

struct CacheEntry {
  std::string key;
  std::string robot;
  std::string description;  // the description as it was named when the entry was built
  std::string created;      // UTC, ISO 8601
  std::filesystem::path directory;
  std::uintmax_t bytes = 0;
};

// Progress lines ("generating ...", "compiling ...") for the caller to show.
using ProgressFunction = std::function<void(const std::string&)>;

std::filesystem::path default_cache_directory();

class RobotCache {
 public:
  explicit RobotCache(std::filesystem::path directory = default_cache_directory());

  const std::filesystem::path& directory() const { return directory_; }
  // The key of a description file (see above). Throws InputError-derived errors of the
  // description layer when the file cannot be read.
  std::string key(const std::string& description_path) const;
  // The robot's kernel table: from the cache when the key is present, else generated, compiled
  // and stored first. The library stays loaded for the life of the process.
  const runtime::KernelTable& load(const std::string& description_path, const ProgressFunction& progress = {});
  // True when the description's entry exists (nothing is built).
  bool contains(const std::string& description_path) const;

  std::vector<CacheEntry> list() const;
  // Removes every entry; returns how many.
  std::size_t clear();

 private:
  std::filesystem::path build_entry(const std::string& description_path, const std::string& key,
                                    const ProgressFunction& progress) const;
  std::filesystem::path directory_;
};

// The compiler command line used for cache entries (for messages and the key).
std::string compiler_command();
std::vector<std::string> compiler_flags();

}  // namespace recoverdyn::compile
