#include "tools/cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace rt::cli {

long long parse_integer(const std::string& option, const std::string& text, long long low, long long high) {
    errno = 0;
    char* end = nullptr;
    const long long value = text.empty() ? 0 : std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || value < low || value > high) {
        std::ostringstream message;
        message << option << " expects a whole number from " << low << " to " << high << ", got '" << text << "'";
        throw std::invalid_argument(message.str());
    }
    return value;
}

double parse_number(const std::string& option, const std::string& text) {
    errno = 0;
    char* end = nullptr;
    const double value = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        throw std::invalid_argument(option + " expects a finite number, got '" + text + "'");
    return value;
}

Vec3 parse_vector(const std::string& option, const std::string& text) {
    Vec3 result;
    std::size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const std::size_t comma = text.find(',', start);
        const bool last = i == 2;
        if (last != (comma == std::string::npos))
            throw std::invalid_argument(option + " expects three numbers x,y,z, got '" + text + "'");
        const std::string part = text.substr(start, last ? std::string::npos : comma - start);
        result[i] = parse_number(option, part);
        start = comma + 1;
    }
    return result;
}

}  // namespace rt::cli
