// Strict parsing of command-line numbers: "12abc", "", "1e999" are errors
// with a message naming the option, never silently 0 or 12.
#pragma once

#include <string>

#include "core/vec3.h"

namespace rt::cli {

// Throw std::invalid_argument with a message like
// "--width expects a whole number from 1 to 16384, got 'abc'".
long long parse_integer(const std::string& option, const std::string& text, long long low, long long high);
double parse_number(const std::string& option, const std::string& text);  // finite
Vec3 parse_vector(const std::string& option, const std::string& text);    // "x,y,z", finite

}  // namespace rt::cli
