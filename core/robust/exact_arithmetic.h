// Error-free transformations: sums and products of doubles together with
// their exact rounding errors (Dekker 1971, Knuth; Ogita, Rump & Oishi 2005).
//
// a + b is rounded to the nearest double. two_sum(a, b) returns that rounded
// sum s AND the error e, so that s + e == a + b exactly. two_product does the
// same for a * b. With them a few critical sums can be computed as if in twice
// the precision, where a plain formula loses all its digits to cancellation,
// e.g. |v - m|² - r² for a ray that starts on a huge sphere.
//
// Written without fused multiply-add (the build forbids contraction), so the
// results are the same on every processor. Valid while nothing overflows:
// for magnitudes up to about 1e150.
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace rt::exact {

// A value hi + lo with |lo| <= half an ulp of hi.
struct Pair {
    double hi = 0.0;
    double lo = 0.0;
};

// s = fl(a + b) and the error e = (a + b) - s, exactly (Knuth's TwoSum).
inline Pair two_sum(double a, double b) {
    const double s = a + b;
    const double b_part = s - a;
    const double a_part = s - b_part;
    return {s, (a - a_part) + (b - b_part)};
}

// Splits a into two halves of 26 bits each, hi + lo == a (Veltkamp).
inline Pair split(double a) {
    const double c = 134217729.0 * a;  // 2^27 + 1
    const double hi = c - (c - a);
    return {hi, a - hi};
}

// p = fl(a * b) and the error e = a * b - p, exactly (Dekker's TwoProduct).
inline Pair two_product(double a, double b) {
    const double p = a * b;
    const Pair x = split(a), y = split(b);
    const double e = ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo;
    return {p, e};
}

// d + a·b, as accurate as if computed in twice the precision and then rounded
// (Ogita, Rump & Oishi's Dot2): the error is about one ulp of the result plus
// 1e-32 times the size of the terms, however much they cancel.
inline double offset_dot(double d, const Vec3& a, const Vec3& b) {
    double sum = d, error = 0.0;
    for (int i = 0; i < 3; ++i) {
        const Pair product = two_product(a[i], b[i]);
        const Pair total = two_sum(sum, product.hi);
        sum = total.hi;
        error += total.lo + product.lo;
    }
    return sum + error;
}

}  // namespace rt::exact
