// Your solution of exercise 8: the box. Its intersect is given: read it.
// The sheet: exercises/en/06-box.md (German: exercises/de/06-quader.md).
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

// Given: the slab test. For each axis the box lies between two parallel planes
// (a "slab"). The ray is inside the x-slab for t between the two values
// where it crosses x = lower.x and x = upper.x, and likewise for y and z.
// It is inside the box where it is inside all three slabs: from the largest
// entry value tmin to the smallest exit value tmax.
double Box::intersect(const Vec3& v, const Vec3& w) const {
    double tmin = -inf;  // the ray enters the last of the three slabs here
    double tmax = inf;   // ... and leaves the first of them here
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0.0) {
            // The ray runs parallel to this slab: inside it always or never.
            if (v[i] <= lower[i] || upper[i] <= v[i]) return inf;
            continue;
        }
        const double tp = (lower[i] - v[i]) / w[i];
        const double tq = (upper[i] - v[i]) / w[i];
        tmin = std::max(tmin, std::min(tp, tq));
        tmax = std::min(tmax, std::max(tp, tq));
    }
    if (tmin <= tmax && 0.0 < tmin) return tmin;
    return inf;
}

// Exercise 8 (Aufgabe 8) — check it with: grader 8
// p is a point on the surface of the box between the corners lower and
// upper (members). Return the outward normal vector of the face p lies on,
// of length 1: one of (±1, 0, 0), (0, ±1, 0), (0, 0, ±1).
Vec3 Box::get_normal(const Vec3& p) const {
    // TODO(ex08): replace this line with your code.
    return {0.0, 0.0, 0.0};  // the zero vector: no light will fall on the box
}

}  // namespace rt
