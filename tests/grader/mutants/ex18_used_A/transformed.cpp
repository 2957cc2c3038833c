// Mutant: the ray mapped with A instead of A⁻¹ (exercise 18).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A * (v - b), A * w);  // MISTAKE: A, not A_inv
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(transpose(A_inv) * shape->get_normal(A_inv * (p - b)));
}

}  // namespace rt
