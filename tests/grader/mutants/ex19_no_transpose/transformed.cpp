// Mutant: the normal mapped with A⁻¹, not its transpose (exercise 19).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(A_inv * shape->get_normal(A_inv * (p - b)));  // MISTAKE: transpose(A_inv)
}

}  // namespace rt
