// Reading numbers from text without ever going through a double: "0.333" is 333/1000,
// "7.3e3" is 7300, "1/3" is 1/3, and "pi/2", "-pi", "3*pi/4" are exact multiples of pi.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace recoverdyn {

// The exact value of `text`, or nullopt when it is not a number in one of the forms above.
std::optional<GiNaC::ex> parse_exact_number(const std::string& text);

// Angles written as decimals (URDF style "1.5707963267948966") that are the correctly rounded
// decimal of a multiple of pi/4 are read as that exact multiple; anything else is left alone.
GiNaC::ex snap_angle_to_pi_multiple(const GiNaC::ex& angle);

// True when `value` is an exact real number (rational, or rational multiple of pi).
bool is_exact_real(const GiNaC::ex& value);

}  // namespace recoverdyn
