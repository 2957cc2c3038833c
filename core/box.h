// The axis-parallel box (cuboid) between the corners lower and upper:
// all points x with lower.x <= x.x <= upper.x, and the same for y and z.
//
// This header is the contract: get_normal() is an exercise, defined in
// student/box.cpp (your solution) and reference/box.cpp (the teacher's).
// intersect() is given in both files: read it, it is the slab test of the sheet.
#pragma once

#include "core/object.h"
#include "core/vec3.h"

namespace rt {

struct Box : Object {
    Vec3 lower;  // corner with the smallest coordinates
    Vec3 upper;  // corner with the largest coordinates

    // Throws SceneError unless lower < upper in every component.
    Box(const Vec3& lower, const Vec3& upper, const Object& look = {});

    // Given: the smallest t > 0 at which the ray v + t*w enters the box, or
    // rt::inf if there is none.
    double intersect(const Vec3& v, const Vec3& w) const;

    // Exercise 8: the outward unit normal at the point p on the box surface.
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
