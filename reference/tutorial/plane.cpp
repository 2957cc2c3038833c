// The tutorial's plane, as its formula reads: s = -(d + n·v) / (n·w).
// A third definition of the contract (rt_naive, rt_naive_student): for the
// numerical bench (bench/numerics), tests/numerics and the grader's self-test
// of its robustness lesson; never into render or a student's grader.
#include "core/plane.h"

namespace rt {

// Exercise 7. Put the ray x = v + s*w into n·x + d = 0:
// n·v + s n·w + d = 0, so s = -(d + n·v) / (n·w).
double Plane::intersect(const Vec3& v, const Vec3& w) const {
    const double nw = dot(n, w);
    // The ray comes from the side n points to only if it runs against n.
    // (This also excludes rays parallel to the plane, where n·w = 0.)
    if (nw < 0.0) {
        const double s = -(d + dot(n, v)) / nw;
        if (s > 0.0) return s;
    }
    return inf;
}

Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
