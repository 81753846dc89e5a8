// Small helpers for writing C++ source text deterministically: double literals that
// round-trip exactly, identifiers, and documentation comments.
#pragma once

#include <string>
#include <vector>

namespace recoverdyn::codegen {

// Shortest text that reads back as exactly `value`, always a floating literal ("2.0", "0.125",
// "1.5e-05"). Non-finite values are an error (constants are folded exactly before this).
std::string double_literal(double value);

// A C++ identifier made from `name` (letters, digits, underscores; never starts with a digit).
std::string identifier(const std::string& name);

// `text` as // comment lines with the given indentation, wrapped at `width` columns.
std::string comment_block(const std::string& text, const std::string& indent = "", std::size_t width = 100);

}  // namespace recoverdyn::codegen
