// libFuzzer harness: the urdf reader (fuzz/reader_entry_points.hpp). Every input must be
// accepted or rejected with a user-input error; anything else aborts (a finding). Inputs over
// 64 KiB are skipped (descriptions are small; the limit keeps each run fast).
// Corpus: tests/data/fuzz/urdf/ (every finding is kept there as a regression input).
#include "fuzz/reader_entry_points.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Relative paths inside an input resolve against the corpus folder.
  static const std::string file = std::string(RECOVERDYN_SOURCE_DIR) + "/tests/data/fuzz/urdf/fuzz_input.urdf";
  if (recoverdyn::fuzz::read_urdf_text(text, file) == recoverdyn::fuzz::ReaderVerdict::unexpected_exception) {
    std::fprintf(stderr, "unexpected exception: %s\n", recoverdyn::fuzz::last_unexpected_message().c_str());
    std::abort();
  }
  return 0;
}
