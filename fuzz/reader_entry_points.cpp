#include "fuzz/reader_entry_points.hpp"

#include "generator/description/description_reader.hpp"
#include "generator/description/urdf_reader.hpp"
#include "runtime/scenario/scenario.hpp"
#include "support/input_error.hpp"
#include "tests/runtime/hand_kernels.hpp"

namespace recoverdyn::fuzz {

namespace {

std::string last_message;

template <class Read>
ReaderVerdict verdict_of(Read read) {
  try {
    read();
    return ReaderVerdict::accepted;
  } catch (const InputError&) {  // DescriptionError, ScenarioError, UsageError, ...
    return ReaderVerdict::rejected;
  } catch (const std::exception& e) {
    last_message = e.what();
    return ReaderVerdict::unexpected_exception;
  } catch (...) {
    last_message = "a non-standard exception";
    return ReaderVerdict::unexpected_exception;
  }
}

}  // namespace

ReaderVerdict read_description_text(const std::string& text, const std::string& file) {
  return verdict_of([&] { parse_robot_description(text, file); });
}

ReaderVerdict read_urdf_text(const std::string& text, const std::string& file) {
  return verdict_of([&] { parse_urdf_description(text, file); });
}

ReaderVerdict read_scenario_text(const std::string& text, const std::string& file) {
  return verdict_of([&] {
    runtime::parse_scenario(text, file, [](const std::string& name) { return test::hand_kernels(name); });
  });
}

const std::string& last_unexpected_message() { return last_message; }

}  // namespace recoverdyn::fuzz
