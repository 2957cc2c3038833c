// Mutant: the mapped normal not made length 1 again (exercise 19).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return transpose(A_inv) * shape->get_normal(A_inv * (p - b));  // MISTAKE: not normalised
}

}  // namespace rt
