// The oracle's number type: __float128 (113-bit significand) where the
// compiler has it, else long double. The oracle recomputes every answer from
// the same rounded double inputs in this type, so its result is the exact
// answer to the question the double code was asked, to about 1e-34.
#pragma once

#include <cmath>

namespace rt::stress {

#if defined(__SIZEOF_FLOAT128__) && !defined(RT_STRESS_NO_FLOAT128)
using Wide = __float128;
inline constexpr int wide_digits = 113;
inline constexpr const char* wide_name = "__float128";
#else
using Wide = long double;
inline constexpr int wide_digits = __LDBL_MANT_DIG__;
inline constexpr const char* wide_name = "long double";
#endif

// True where Wide is wider than double by enough to judge double results
// (not on platforms where long double is double, e.g. MSVC or macOS ARM).
inline constexpr bool oracle_is_wider = wide_digits >= 64;

inline Wide wabs(Wide x) { return x < 0 ? -x : x; }

// Square root in Wide: Newton's iteration from the double root, each step
// doubling the correct digits (53 -> 106 -> 113+). Needs no libquadmath.
inline Wide wsqrt(Wide x) {
    if (!(x > 0)) return x == 0 ? Wide(0) : Wide(NAN);
    const double seed = std::sqrt(double(x));
    if (!(seed > 0.0) || !std::isfinite(seed)) return Wide(seed);
    Wide y = seed;
    for (int k = 0; k < 3; ++k) y = (y + x / y) / 2;
    return y;
}

}  // namespace rt::stress
