// The tutorial's formulas, literally, as plain function templates (float,
// double, long double): what the stress suite compares the robust reference
// with. Each mirrors the tutorial's Python line by line; see SPEC.md.
#pragma once

#include <cmath>
#include <limits>

#include "grader/robustness/stress/vec.h"

namespace rt::stress::naive {

template <typename T> constexpr T none = std::numeric_limits<T>::infinity();

// b² - 4ac; the first root with t > 0 where the ray enters.
template <typename T>
T sphere(const V3<T>& v, const V3<T>& w, const V3<T>& m, T r) {
    const T a = dot(w, w);
    const V3<T> mv = v - m;
    const T b = T(2) * dot(w, mv);
    const T c = dot(mv, mv) - r * r;
    const T discriminant = b * b - T(4) * a * c;
    if (discriminant < T(0)) return none<T>;
    const T t0 = (-b - std::sqrt(discriminant)) / (T(2) * a);
    if (t0 > T(0) && dot(v + t0 * w - m, w) < T(0)) return t0;
    const T t1 = (-b + std::sqrt(discriminant)) / (T(2) * a);
    if (t1 > T(0) && dot(v + t1 * w - m, w) < T(0)) return t1;
    return none<T>;
}

// s = -(d + n·v) / (n·w) if n·w < 0 and s > 0.
template <typename T>
T plane(const V3<T>& v, const V3<T>& w, const V3<T>& n, T d) {
    const T nw = dot(n, w);
    if (nw < T(0)) {
        const T s = -(d + dot(n, v)) / nw;
        if (s > T(0)) return s;
    }
    return none<T>;
}

// The slab test as given to the students.
template <typename T>
T box(const V3<T>& v, const V3<T>& w, const V3<T>& lower, const V3<T>& upper) {
    T tmin = -none<T>, tmax = none<T>;
    for (int i = 0; i < 3; ++i) {
        if (w[i] == T(0)) {
            if (v[i] <= lower[i] || upper[i] <= v[i]) return none<T>;
            continue;
        }
        const T tp = (lower[i] - v[i]) / w[i];
        const T tq = (upper[i] - v[i]) / w[i];
        tmin = std::max(tmin, std::min(tp, tq));
        tmax = std::min(tmax, std::max(tp, tq));
    }
    if (tmin <= tmax && T(0) < tmin) return tmin;
    return none<T>;
}

// The face of k = argmax |(p - centre) / edges|.
template <typename T>
V3<T> box_normal(const V3<T>& p, const V3<T>& lower, const V3<T>& upper) {
    const V3<T> centre = T(0.5) * (lower + upper);
    const V3<T> edges = upper - lower;
    const V3<T> q{(p.x - centre.x) / edges.x, (p.y - centre.y) / edges.y, (p.z - centre.z) / edges.z};
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::fabs(q[i]) > std::fabs(q[k])) k = i;
    V3<T> normal{};
    normal[k] = q[k] > T(0) ? T(1) : (q[k] < T(0) ? T(-1) : T(0));
    return normal;
}

}  // namespace rt::stress::naive
