// The formulas of reference/ as function templates, so that the bench can run
// them in float and long double too. In double they give exactly the results
// of reference/ (tests/numerics checks it bit for bit): read the comments
// there, these are the same steps.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "grader/robustness/stress/vec.h"

namespace rt::stress::robust {

template <typename T> constexpr T none = std::numeric_limits<T>::infinity();

template <typename T> struct Pair { T hi, lo; };

template <typename T> Pair<T> two_sum(T a, T b) {
    const T s = a + b;
    const T b_part = s - a;
    const T a_part = s - b_part;
    return {s, (a - a_part) + (b - b_part)};
}

template <typename T> Pair<T> two_product(T a, T b) {
    // Veltkamp's split into halves of ceil(digits / 2) bits.
    const T splitter = std::ldexp(T(1), (std::numeric_limits<T>::digits + 1) / 2) + T(1);
    auto split = [&](T x) {
        const T c = splitter * x;
        const T hi = c - (c - x);
        return Pair<T>{hi, x - hi};
    };
    const T p = a * b;
    const Pair<T> x = split(a), y = split(b);
    return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
}

template <typename T> T offset_dot(T d, const V3<T>& a, const V3<T>& b) {
    T sum = d, error = T(0);
    for (int i = 0; i < 3; ++i) {
        const Pair<T> product = two_product(a[i], b[i]);
        const Pair<T> total = two_sum(sum, product.hi);
        sum = total.hi;
        error += total.lo + product.lo;
    }
    return sum + error;
}

template <typename T> T accurate_c(const V3<T>& s, const V3<T>& e, T r) {
    T sum = T(0), error = T(0);
    for (int i = 0; i < 3; ++i) {
        const Pair<T> square = two_product(s[i], s[i]);
        const Pair<T> total = two_sum(sum, square.hi);
        sum = total.hi;
        error += total.lo + square.lo + (T(2) * s[i] + e[i]) * e[i];
    }
    const Pair<T> r2 = two_product(r, r);
    const Pair<T> total = two_sum(sum, -r2.hi);
    return total.hi + (error + total.lo - r2.lo);
}

template <typename T>
T sphere(const V3<T>& v, const V3<T>& w, const V3<T>& m, T r) {
    const T a = dot(w, w);
    const V3<T> f = v - m;
    T b, discriminant, c;
    if (dot(f, f) >= T(4) * r * r) {
        b = -dot(f, w);
        if (!(b > T(0))) return none<T>;
        c = dot(f, f) - r * r;
        const V3<T> offset = f + (b / a) * w;
        discriminant = a * (r * r - dot(offset, offset));
    } else {
        const V3<T> e{two_sum(v.x, -m.x).lo, two_sum(v.y, -m.y).lo, two_sum(v.z, -m.z).lo};
        b = -(dot(f, w) + dot(e, w));
        if (!(b > T(0))) return none<T>;
        c = accurate_c(f, e, r);
        discriminant = b * b - a * c;
    }
    if (!(discriminant > T(0))) return none<T>;
    const T t = c / (b + std::sqrt(discriminant));
    return t > T(0) ? t : none<T>;
}

template <typename T> T plane_sum(T d, const V3<T>& a, const V3<T>& b) {
    const T x = a.x * b.x, y = a.y * b.y, z = a.z * b.z;
    const T plain = d + ((x + y) + z);
    const T size = std::fabs(d) + std::fabs(x) + std::fabs(y) + std::fabs(z);
    if (std::fabs(plain) * T(2) >= size) return plain;
    return offset_dot(d, a, b);
}

template <typename T>
T plane(const V3<T>& v, const V3<T>& w, const V3<T>& n, T d) {
    const T nw = plane_sum(T(0), n, w);
    if (!(nw < T(0))) return none<T>;
    const T s = -plane_sum(d, n, v) / nw;
    return s > T(0) ? s : none<T>;
}

template <typename T>
T box(const V3<T>& v, const V3<T>& w, const V3<T>& lower, const V3<T>& upper) {
    T tmin = -none<T>, tmax = none<T>;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == T(0)) {
            if (!(lower[i] < v[i] && v[i] < upper[i])) return none<T>;
            continue;
        }
        const T tp = (lower[i] - v[i]) / w[i];
        const T tq = (upper[i] - v[i]) / w[i];
        if (std::isnan(tp) || std::isnan(tq)) return none<T>;
        tmin = std::max(tmin, std::min(tp, tq));
        tmax = std::min(tmax, std::max(tp, tq));
    }
    if (tmin <= tmax && T(0) < tmin) return tmin;
    return none<T>;
}

template <typename T>
V3<T> box_normal(const V3<T>& p, const V3<T>& lower, const V3<T>& upper) {
    int axis = 0;
    T side = T(-1), nearest = none<T>;
    for (int i = 0; i < 3; ++i) {
        const T below = std::fabs(p[i] - lower[i]);
        const T above = std::fabs(upper[i] - p[i]);
        if (below < nearest) nearest = below, axis = i, side = T(-1);
        if (above < nearest) nearest = above, axis = i, side = T(1);
    }
    V3<T> normal{};
    normal[axis] = side;
    return normal;
}

}  // namespace rt::stress::robust
