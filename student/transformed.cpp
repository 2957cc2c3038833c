// Your solution of exercises 18 and 19: an object under an affine map.
// The sheet: exercises/en/11-affine-maps.md (German: exercises/de/11-affine-abbildungen.md).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

// Exercise 18 (Aufgabe 18) — check it with: grader 18
// The object is the shape `shape` (in its own coordinates) under the map
// x -> A x + b; A_inv is A⁻¹ (members of this struct). The ray is v + t*w.
// Map the ray into the shape's own coordinates and let the shape answer:
// shape->intersect(v', w') gives the t you return. Useful: A_inv * x (a matrix
// times a vector), v - b.
double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    // TODO(ex18): replace this line with your code.
    return inf;  // "no hit": the scene renders without the mapped object
}

// Exercise 19 (Aufgabe 19) — check it with: grader 19
// p is a point on the mapped object. Map it into the shape's coordinates,
// ask shape->get_normal() there, and map that normal back into the scene,
// the way the sheet shows (it is NOT A times the normal). Return it with
// length 1. Useful: transpose(M), normalize(a).
Vec3 Transformed::get_normal(const Vec3& p) const {
    // TODO(ex19): replace this line with your code.
    return {0.0, 0.0, 0.0};  // the zero vector: no light will fall on the mapped object
}

}  // namespace rt
