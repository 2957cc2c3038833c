// Mutant: the normal mapped with A, like a direction (exercise 19).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(A * shape->get_normal(A_inv * (p - b)));  // MISTAKE: (A⁻¹)ᵀ, not A
}

}  // namespace rt
