// Your solution of exercise 7: the plane.
// The sheet: exercises/en/05-plane.md (German: exercises/de/05-ebene.md).
#include "core/plane.h"

namespace rt {

// Exercise 7 (Aufgabe 7) — check it with: grader 7
// The plane is the set of points x with n·x + d = 0 (members n and d); it
// can only be hit from the side that n points to. The ray is v + t*w, t > 0.
// Return the t > 0 at which the ray meets the plane coming from that side,
// or rt::inf if there is none (the ray runs away from it, alongside it, or
// comes from the other side).
double Plane::intersect(const Vec3& v, const Vec3& w) const {
    // TODO(ex07): replace this line with your code.
    return inf;  // "no hit": the plane stays invisible
}

// Given: the normal of a plane is the same everywhere.
Vec3 Plane::get_normal(const Vec3&) const { return normalize(n); }

}  // namespace rt
