// The readers the fuzzers drive, with one verdict per input: accepted, rejected with a
// user-input error (DescriptionError, ScenarioError, UsageError: the CLI's exit status 2), or
// any other exception (a bug: the fuzz harnesses abort on it, the corpus replay test fails).
// Shared by fuzz/*_fuzzer.cpp and tests/inputs/fault_handling_test.cpp.
#pragma once

#include <string>

namespace recoverdyn::fuzz {

enum class ReaderVerdict { accepted, rejected, unexpected_exception };

// A robot description (YAML) or an overlay; `file` locates relative paths (overlay urdf:).
ReaderVerdict read_description_text(const std::string& text, const std::string& file);
// A URDF file's text, imported with the default options (fixed base at the root link).
ReaderVerdict read_urdf_text(const std::string& text, const std::string& file);
// A scenario; its robot description is read from disk relative to `file`, its kernels are the
// hand-written closed-form kernels of tests/runtime (no generated code needed).
ReaderVerdict read_scenario_text(const std::string& text, const std::string& file);

// The text of the last unexpected exception (for messages).
const std::string& last_unexpected_message();

}  // namespace recoverdyn::fuzz
