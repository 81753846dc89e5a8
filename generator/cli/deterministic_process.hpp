// Byte-stable output for every subcommand (derive, analyze, generate, ...).
#pragma once

namespace recoverdyn::cli {

// GiNaC orders the operands of sums and products by hashes that include the addresses of its
// type-info objects, so with address-space randomization two runs can print differently ordered
// (equal) expressions. Re-executes the program once with randomization off (personality
// ADDR_NO_RANDOMIZE) so that the same input and build give the same bytes. Returns (doing
// nothing) where the kernel refuses, where randomization is already off, or on exec failure.
void run_without_address_randomization();

}  // namespace recoverdyn::cli
