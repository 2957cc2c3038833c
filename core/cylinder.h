// The finite cylinder with lids (sheet 10). Its axis is the line c + h*a
// (a a unit vector); it holds all points x whose height h = (x - c)·a lies
// between h0 and h1 and whose distance from the axis is at most r. Its
// surface is the curved side (distance exactly r) and the two lids, the discs
// at the heights h0 (bottom, normal -a) and h1 (top, normal +a).
//
// This header is the contract: the two member functions below are exercises.
// They are defined in student/cylinder.cpp (your solution) and in
// reference/cylinder.cpp (the teacher's).
#pragma once

#include "core/object.h"
#include "core/vec3.h"

namespace rt {

struct Cylinder : Object {
    Vec3 c;     // a point on the axis: height 0
    Vec3 a;     // direction of the axis, a unit vector (the constructor normalises it)
    double r;   // radius, > 0
    double h0;  // height of the bottom lid
    double h1;  // height of the top lid, > h0

    // Throws SceneError if a is the zero vector, r <= 0, h0 >= h1 or any
    // number is not finite.
    Cylinder(const Vec3& c, const Vec3& a, double r, double h0, double h1, const Object& look = {});

    // Exercise 12: the smallest t > 0 at which the ray v + t*w enters the
    // cylinder from outside (through the curved side or a lid), or rt::inf
    // if there is none.
    double intersect(const Vec3& v, const Vec3& w) const;

    // Exercise 13: the outward unit normal at the point p on the surface.
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
