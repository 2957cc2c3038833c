// The tutorial's box: its slab test and the normal from (p - centre) / edges.
// A third definition of the contract (rt_naive, rt_naive_student): for the
// numerical bench (bench/numerics), tests/numerics and the grader's self-test
// of its robustness lesson; never into render or a student's grader.
#include <algorithm>
#include <cmath>

#include "core/box.h"

namespace rt {

// The slab test. For each axis the box lies between two parallel planes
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

// Exercise 8. Move the point into the cube [-0.5, 0.5]³ around the origin:
// the face it lies on is the one of the coordinate with the largest size.
Vec3 Box::get_normal(const Vec3& p) const {
    const Vec3 centre = 0.5 * (lower + upper);
    const Vec3 edges = upper - lower;
    const Vec3 q{(p.x - centre.x) / edges.x, (p.y - centre.y) / edges.y, (p.z - centre.z) / edges.z};

    int k = 0;  // the axis of the largest |q_k|; the first one on a tie
    for (int i = 1; i < 3; ++i)
        if (std::fabs(q[i]) > std::fabs(q[k])) k = i;

    Vec3 normal{0.0, 0.0, 0.0};
    normal[k] = q[k] > 0.0 ? 1.0 : (q[k] < 0.0 ? -1.0 : 0.0);
    return normal;
}

}  // namespace rt
