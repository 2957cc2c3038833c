// Mutant: the shift b forgotten (exercise 18).
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * v, A_inv * w);  // MISTAKE: v - b
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(transpose(A_inv) * shape->get_normal(A_inv * (p - b)));
}

}  // namespace rt
