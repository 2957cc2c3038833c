// The plane of all points x with n·x + d = 0. The normal n points into the
// half-space the plane is seen from ("outside"); n need not have length 1.
//
// This header is the contract: intersect() is an exercise, defined in
// student/plane.cpp (your solution) and reference/plane.cpp (the teacher's).
#pragma once

#include "core/object.h"
#include "core/vec3.h"

namespace rt {

struct Plane : Object {
    Vec3 n;    // normal vector of the plane equation, not zero
    double d;  // constant of the plane equation n·x + d = 0

    // Throws SceneError if n is the zero vector or any number is not finite.
    Plane(const Vec3& n, double d, const Object& look = {});

    // Exercise 7: the t > 0 at which the ray v + t*w meets the plane coming
    // from the side n points to, or rt::inf if there is none.
    double intersect(const Vec3& v, const Vec3& w) const;

    // The unit normal n/|n| (the same at every point; given, not an exercise).
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
