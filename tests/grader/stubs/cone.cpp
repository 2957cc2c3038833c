// Your solution of exercises 15 and 16: the cone with its base.
// The sheet: exercises/en/10-cylinder-cone.md (German: exercises/de/10-zylinder-kegel.md).
#include <cmath>  // std::sqrt, std::cos, std::fabs

#include "core/cone.h"

namespace rt {

// Exercise 15 (Aufgabe 15) — check it with: grader 15
// The ray is v + t*w with t > 0. The cone has its tip at apex, the unit axis
// direction a (from the tip into the cone), the angle between axis and side
// `angle` and the base at the height `height` (members of this struct; the
// height of a point x is (x - apex)·a, the base's radius base_radius()).
// Return the smallest t > 0 at which the ray ENTERS the cone from outside,
// through the curved side or through the base, or rt::inf if there is no
// such t. Useful: dot(a, b), std::sqrt(x), std::cos(x).
double Cone::intersect(const Vec3& v, const Vec3& w) const {
    // TODO(ex15): replace this line with your code.
    return inf;  // "no hit": the scene renders without the cone
}

// Exercise 16 (Aufgabe 16) — check it with: grader 16
// p is a point on the surface: on the curved side or on the base. Return
// the outward normal vector at p, of length 1. Useful: normalize(a).
Vec3 Cone::get_normal(const Vec3& p) const {
    // TODO(ex16): replace this line with your code.
    return {0.0, 0.0, 0.0};  // the zero vector: no light will fall on the cone
}

}  // namespace rt
