// The finite cone with its base disc (sheet 10). Its tip is the apex, its
// axis runs from the apex along the unit vector a; the angle between the axis
// and the cone's side is `angle` (half the opening angle). It holds all
// points x whose height h = (x - apex)·a lies between 0 and `height` and
// whose distance from the axis is at most h·tan(angle). Its surface is the
// curved side and the base, the disc at the height `height` (normal +a).
//
// This header is the contract: the two member functions below are exercises.
// They are defined in student/cone.cpp (your solution) and in
// reference/cone.cpp (the teacher's).
#pragma once

#include "core/object.h"
#include "core/vec3.h"

namespace rt {

struct Cone : Object {
    Vec3 apex;      // the tip
    Vec3 a;         // direction of the axis from the tip, a unit vector (normalised by the constructor)
    double angle;   // between the axis and the side, in radians: 0 < angle < pi/2
    double height;  // of the base above the tip, > 0

    // Throws SceneError if a is the zero vector, the angle is not between 0
    // and pi/2, height <= 0 or any number is not finite.
    Cone(const Vec3& apex, const Vec3& a, double angle, double height, const Object& look = {});

    // The radius of the base disc: height * tan(angle).
    double base_radius() const;

    // Exercise 15: the smallest t > 0 at which the ray v + t*w enters the
    // cone from outside (through the curved side or the base), or rt::inf if
    // there is none.
    double intersect(const Vec3& v, const Vec3& w) const;

    // Exercise 16: the outward unit normal at the point p on the surface.
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
