// An object moved, turned, stretched or sheared by an affine map (sheet 11):
// the shape `shape` is given in its own coordinates, and the map
// x -> A x + b puts it into the scene. A sphere mapped so is an ellipsoid, a
// box a parallelepiped ("Spat"), a cylinder may lie at any angle.
//
//   rt::Transformed egg(rt::Sphere({0, 0, 0}, 1.0, red), rt::Mat3::scaling(2, 1, 1), {5, 0, 1});
//
// Instead of mapping the object, the two functions map the ray and the
// normal: the ray into the shape's own coordinates (there the shape's own
// intersect() answers), the normal back into the scene's.
//
// This header is the contract: the two member functions below are exercises.
// They are defined in student/transformed.cpp (your solution) and in
// reference/transformed.cpp (the teacher's).
#pragma once

#include <memory>

#include "core/mat3.h"
#include "core/object.h"
#include "core/vec3.h"

namespace rt {

class SceneObject;

struct Transformed : Object {
    Mat3 A;      // the linear part of the map x -> A x + b
    Vec3 b;      // the shift
    Mat3 A_inv;  // A⁻¹, computed once by the constructor
    std::shared_ptr<const SceneObject> shape;  // the object in its own coordinates

    // The colour and weights are the shape's. Throws SceneError if A has no
    // inverse (det A = 0, e.g. a stretch by 0) or any number is not finite.
    Transformed(const SceneObject& shape, const Mat3& A, const Vec3& b);

    // Exercise 18: the smallest t > 0 at which the ray v + t*w enters the
    // mapped object from outside, or rt::inf. (The same t as for the ray
    // mapped into the shape's own coordinates.)
    double intersect(const Vec3& v, const Vec3& w) const;

    // Exercise 19: the outward unit normal at the point p on the mapped object.
    Vec3 get_normal(const Vec3& p) const;
};

}  // namespace rt
