// The sphere with centre m and radius r: all points x with |x - m| = r.
//
// This header is the contract: the two member functions below are exercises.
// They are defined in student/sphere.cpp (your solution) and in
// reference/sphere.cpp (the teacher's); the rest of the engine only calls them.
#pragma once

#include "core/object.h"
#include "core/vec3.h"

namespace rt {

struct Sphere : Object {
    Vec3 m;    // centre
    double r;  // radius, > 0

    // Throws SceneError if r <= 0 or any number is not finite.
    Sphere(const Vec3& m, double r, const Object& look = {});

    // Exercise 2: the smallest t > 0 at which the ray v + t*w enters the
    // sphere from outside, or rt::inf if there is none.
    double intersect(const Vec3& v, const Vec3& w) const;

    // Exercise 4: the outward unit normal at the point p on the sphere.
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
