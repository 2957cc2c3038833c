// An object under an affine map as sheet 11 solves it: the same two lines as reference/ (the map itself has
// nothing to make more exact); a third definition of the contract (see sphere.cpp).
#include <cmath>

#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

// Exercise 18. The point x = v + t w of the scene is the point
// A⁻¹ (x - b) = A⁻¹ (v - b) + t A⁻¹ w of the shape's own coordinates: the
// start is moved back by b and mapped, the direction only mapped (a
// direction has no position to move). The parameter t is the same on both
// rays, so the shape's own answer is the answer.
double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

// Exercise 19. A direction d along the surface maps to A d, and the normal
// must stay perpendicular to every such direction: n·(A d) = (Aᵀ n)·d, so
// n = (A⁻¹)ᵀ n' for the shape's normal n' (then (Aᵀ n)·d = n'·d = 0). Its
// length changes: made 1 again at the end.
Vec3 Transformed::get_normal(const Vec3& p) const {
    const Vec3 inner = shape->get_normal(A_inv * (p - b));
    return normalize(transpose(A_inv) * inner);
}

}  // namespace rt
