// Reference solution of exercise 8: the box, with its (given) slab test made
// safe for every input.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

// The slab test. For each axis the box lies between two parallel planes
// (a "slab"). The ray is inside the x-slab for t between the two values
// where it crosses x = lower.x and x = upper.x, and likewise for y and z.
// It is inside the box where it is inside all three slabs: from the largest
// entry value tmin to the smallest exit value tmax.
//
// Every kind of input gets one consistent answer: w_i = +0 and w_i = -0 are
// the same (the ray runs parallel to the slab), a ray lying in a face plane
// is outside the slab (the box is hit from outside only), and a NaN anywhere
// means "no hit" (std::max would silently drop a NaN and keep the rest).
double Box::intersect(const Vec3& v, const Vec3& w) const {
    double tmin = -inf;  // the ray enters the last of the three slabs here
    double tmax = inf;   // ... and leaves the first of them here
    for (int i = 0; i < 3; ++i) {
        if (w[i] == 0.0) {
            // Parallel to this slab: inside it always or never. Dividing
            // instead would give 0/0 = NaN for a ray in the face plane.
            if (!(lower[i] < v[i] && v[i] < upper[i])) return inf;
            continue;
        }
        const double tp = (lower[i] - v[i]) / w[i];
        const double tq = (upper[i] - v[i]) / w[i];
        if (std::isnan(tp) || std::isnan(tq)) return inf;
        tmin = std::max(tmin, std::min(tp, tq));
        tmax = std::min(tmax, std::max(tp, tq));
    }
    if (tmin <= tmax && 0.0 < tmin) return tmin;
    return inf;
}

// Exercise 8. p lies on the face it is nearest to. The distances to the six
// face planes are computed directly, |p_i - lower_i| and |upper_i - p_i|:
// for the face p lies on this difference is exact (Sterbenz's lemma), even
// for a box 1e8 away from the origin. (Measuring p against the centre in
// units of the edge lengths, (p - centre) / (upper - lower), rounds the
// centre and mixes up the faces of a thin box near its edges.)
Vec3 Box::get_normal(const Vec3& p) const {
    int axis = 0;        // the axis of the nearest face
    double side = -1.0;  // -1: the face at lower, +1: the face at upper
    double nearest = inf;
    for (int i = 0; i < 3; ++i) {
        const double below = std::fabs(p[i] - lower[i]);
        const double above = std::fabs(upper[i] - p[i]);
        if (below < nearest) nearest = below, axis = i, side = -1.0;
        if (above < nearest) nearest = above, axis = i, side = 1.0;
    }
    Vec3 normal{0.0, 0.0, 0.0};
    normal[axis] = side;
    return normal;
}

}  // namespace rt
