#include "generator/compile/robot_cache.hpp"

#include "generator/codegen/robot_library.hpp"
#include "generator/compile/content_hash.hpp"
#include "generator/compile/embedded_runtime_headers.hpp"
#include "generator/description/description_reader.hpp"
#include "runtime/model/shared_library_robot.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <system_error>

namespace recoverdyn::compile {

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("robot cache: cannot write " + path.string());
}

// The files a description reads: itself and, for an overlay, the URDF its `urdf:` key names
// (relative to the overlay's directory).
std::vector<fs::path> description_files(const std::string& description_path) {
  std::vector<fs::path> files{fs::path(description_path)};
  if (fs::path(description_path).extension() == ".urdf") return files;
  try {
    YAML::Node node = YAML::LoadFile(description_path);
    if (node.IsMap() && node["urdf"] && node["urdf"].IsScalar())
      files.push_back(fs::path(description_path).parent_path() / node["urdf"].Scalar());
  } catch (const YAML::Exception&) {
    // An unreadable description fails with its own message when it is read to be generated.
  }
  return files;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// `$CXX --version` (first line), or "" when the compiler does not run.
std::string compiler_version() {
  static std::once_flag once;
  static std::string version;
  std::call_once(once, [] {
    std::string command = shell_quote(compiler_command()) + " --version 2>/dev/null";
    if (FILE* pipe = ::popen(command.c_str(), "r")) {
      char buffer[512];
      while (std::fgets(buffer, sizeof buffer, pipe)) version += buffer;
      if (::pclose(pipe) != 0) version.clear();
    }
  });
  return version;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return text;
}

// An exclusive lock on <cache>/<key>.lock for the life of the object: concurrent first runs of
// one robot compile it once (the rename keeps entries whole even without it).
class EntryLock {
 public:
  explicit EntryLock(const fs::path& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~EntryLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

 private:
  int fd_;
};

std::map<std::string, std::string> read_entry_text(const fs::path& file) {
  std::map<std::string, std::string> fields;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    auto colon = line.find(": ");
    if (colon != std::string::npos) fields[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return fields;
}

std::uintmax_t directory_bytes(const fs::path& dir) {
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file(ec)) total += e.file_size(ec);
  return total;
}

}  // namespace

std::string compiler_command() {
  const char* cxx = std::getenv("CXX");
  return cxx && *cxx ? cxx : "c++";
}

// The flags of the built-in robots' Release build (CMake's -O3 -DNDEBUG, C++17), position
// independent for a shared library: the same kernels run at the same speed and give the same
// numbers as the built-in ones.
std::vector<std::string> compiler_flags() { return {"-std=c++17", "-O3", "-DNDEBUG", "-fPIC", "-shared"}; }

fs::path default_cache_directory() {
  if (const char* dir = std::getenv("RECOVERDYN_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "recoverdyn";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "recoverdyn";
  return fs::temp_directory_path() / "recoverdyn-cache";
}

RobotCache::RobotCache(fs::path directory) : directory_(std::move(directory)) {}

std::string RobotCache::key(const std::string& description_path) const {
  ContentHash hash;
  for (const fs::path& file : description_files(description_path)) {
    hash.add("file", file.filename().string());
    hash.add("bytes", read_bytes(file));
  }
  hash.add("generator", generator_identity());
  hash.add("compiler", compiler_command() + "\n" + compiler_version());
  for (const auto& flag : compiler_flags()) hash.add("flag", flag);
  return hash.hex().substr(0, 32);
}

bool RobotCache::contains(const std::string& description_path) const {
  return fs::exists(directory_ / key(description_path) / "entry.txt");
}

fs::path RobotCache::build_entry(const std::string& description_path, const std::string& key,
                                 const ProgressFunction& progress) const {
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  RobotDescription robot = read_robot_description(description_path);
  say(fmt::format("generating kernels for {} ({})", robot.name, description_path));
  codegen::GeneratedLibrary lib =
      codegen::generate_robot_library(robot, fs::path(description_path).filename().string());
  const fs::path scratch = directory_ / fmt::format(".build-{}-{}", key, ::getpid());
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  for (const auto& file : lib.files) write_text(scratch / file.name, file.content);
  for (const auto& header : embedded_runtime_headers()) write_text(scratch / "include" / header.path, header.text);
  write_text(scratch / "entry.cpp",
             fmt::format("// The entry point recoverdyn looks up with dlsym (runtime/model/shared_library_robot.hpp).\n"
                         "#include \"runtime/model/kernel_table.hpp\"\n\n"
                         "namespace recoverdyn::generated::{0} {{\nconst runtime::KernelTable& kernel_table();\n}}\n\n"
                         "extern \"C\" const recoverdyn::runtime::KernelTable* recoverdyn_kernel_table() {{\n"
                         "  return &recoverdyn::generated::{0}::kernel_table();\n}}\n",
                         lib.robot));
  const fs::path library = scratch / ("lib" + lib.robot + ".so");
  std::string command = "cd " + shell_quote(scratch.string()) + " && " + shell_quote(compiler_command());
  for (const auto& flag : compiler_flags()) command += " " + flag;
  command += " -Iinclude -I. " + lib.robot + ".cpp " + lib.robot + "_kernel_table.cpp entry.cpp -o " +
             shell_quote(library.filename().string()) + " > build.log 2>&1";
  say(fmt::format("compiling {} with {} (log: {})", robot.name, compiler_command(),
                  (directory_ / key / "build.log").string()));
  const int status = std::system(command.c_str());
  if (status != 0 || !fs::exists(library)) {
    // Keep the failed build's log where the message says, outside any entry.
    const fs::path failed = directory_ / ("failed-" + key);
    fs::remove_all(failed);
    fs::rename(scratch, failed);
    const bool missing = WIFEXITED(status) && WEXITSTATUS(status) == 127;
    throw CompileError(fmt::format("{}: cannot compile the generated kernels of {}: {} (compiler '{}'; log: {})",
                                   description_path, robot.name,
                                   missing ? "the C++ compiler was not found (set CXX or install g++)"
                                           : "the compiler failed",
                                   compiler_command(), (failed / "build.log").string()));
  }
  std::string flags;
  for (const auto& flag : compiler_flags()) flags += (flags.empty() ? "" : " ") + flag;
  write_text(scratch / "entry.txt", fmt::format("robot: {}\ndescription: {}\ncreated: {}\ncompiler: {}\nflags: {}\n",
                                                lib.robot, fs::absolute(description_path).lexically_normal().string(),
                                                utc_now(), compiler_command(), flags));
  const fs::path entry = directory_ / key;
  std::error_code ec;
  fs::rename(scratch, entry, ec);
  if (ec) fs::remove_all(scratch);  // another process renamed its complete entry first: use it
  return entry;
}

const runtime::KernelTable& RobotCache::load(const std::string& description_path, const ProgressFunction& progress) {
  fs::create_directories(directory_);
  const std::string k = key(description_path);
  fs::path entry = directory_ / k;
  if (!fs::exists(entry / "entry.txt")) {
    EntryLock lock(directory_ / (k + ".lock"));
    if (!fs::exists(entry / "entry.txt")) entry = build_entry(description_path, k, progress);
  }
  const std::string robot = read_entry_text(entry / "entry.txt")["robot"];
  return runtime::load_robot_library((entry / ("lib" + robot + ".so")).string());
}

std::vector<CacheEntry> RobotCache::list() const {
  std::vector<CacheEntry> entries;
  std::error_code ec;
  if (!fs::is_directory(directory_, ec)) return entries;
  for (const auto& e : fs::directory_iterator(directory_, ec)) {
    if (!e.is_directory() || !fs::exists(e.path() / "entry.txt")) continue;
    auto fields = read_entry_text(e.path() / "entry.txt");
    entries.push_back({e.path().filename().string(), fields["robot"], fields["description"], fields["created"], e.path(),
                       directory_bytes(e.path())});
  }
  std::sort(entries.begin(), entries.end(), [](const CacheEntry& a, const CacheEntry& b) {
    return a.robot != b.robot ? a.robot < b.robot : a.key < b.key;
  });
  return entries;
}

std::size_t RobotCache::clear() {
  std::size_t count = 0;
  std::error_code ec;
  if (!fs::is_directory(directory_, ec)) return 0;
  // Only what the cache itself makes: entries, their locks, builds in progress or failed.
  std::vector<fs::path> doomed;
  for (const auto& e : fs::directory_iterator(directory_, ec)) {
    const std::string name = e.path().filename().string();
    const bool entry = e.is_directory() && fs::exists(e.path() / "entry.txt");
    if (entry) ++count;
    if (entry || e.path().extension() == ".lock" || name.rfind(".build-", 0) == 0 || name.rfind("failed-", 0) == 0)
      doomed.push_back(e.path());
  }
  for (const auto& path : doomed) fs::remove_all(path, ec);
  return count;
}

}  // namespace recoverdyn::compile
