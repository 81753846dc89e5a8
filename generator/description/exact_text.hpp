// Exact numbers <-> text that parse_exact_number reads back to the same value, and the exact
// decimal behind a double (URDF files store doubles).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace recoverdyn {

// "0.0333", "1/3", "-3*pi/4", "pi/2": exact decimals when the denominator is 2^a 5^b, else a
// fraction; rational multiples of pi as k*pi/m. nullopt for anything else (symbols, sqrt(2)).
std::optional<std::string> exact_number_text(const GiNaC::ex& value);

// The shortest decimal that reads back to `value` as a double ("0.1" for 0.1), as an exact
// rational: the number the author of a URDF file most likely wrote. nullopt for NaN / Inf.
std::optional<GiNaC::numeric> exact_decimal_of_double(double value);

// Shortest round-trip text of a double ("0.1", "1e-05", "-2.5").
std::string shortest_double_text(double value);

}  // namespace recoverdyn
