// Your solution of exercises 12 and 13: the cylinder with lids.
// The sheet: exercises/en/10-cylinder-cone.md (German: exercises/de/10-zylinder-kegel.md).
#include <cmath>  // std::sqrt, std::fabs

#include "core/cylinder.h"

namespace rt {

// Exercise 12 (Aufgabe 12) — check it with: grader 12
// The ray is v + t*w with t > 0. The cylinder has the axis point c, the unit
// axis direction a, the radius r and the lids at the heights h0 and h1
// (members of this struct; the height of a point x is (x - c)·a).
// Return the smallest t > 0 at which the ray ENTERS the cylinder from
// outside, through the curved side or through a lid, or rt::inf if there is
// no such t. Useful: dot(a, b), std::sqrt(x).
double Cylinder::intersect(const Vec3& v, const Vec3& w) const {
    // TODO(ex12): replace this line with your code.
    return inf;  // "no hit": the scene renders without the cylinder
}

// Exercise 13 (Aufgabe 13) — check it with: grader 13
// p is a point on the surface: on the curved side or on a lid. Return the
// outward normal vector at p, of length 1. Useful: normalize(a), std::fabs(x).
Vec3 Cylinder::get_normal(const Vec3& p) const {
    // TODO(ex13): replace this line with your code.
    return {0.0, 0.0, 0.0};  // the zero vector: no light will fall on the cylinder
}

}  // namespace rt
