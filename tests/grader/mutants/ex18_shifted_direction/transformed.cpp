// Mutant: the direction shifted by b as well (exercise 18).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * (w - b));  // MISTAKE: a direction is not shifted
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(transpose(A_inv) * shape->get_normal(A_inv * (p - b)));
}

}  // namespace rt
