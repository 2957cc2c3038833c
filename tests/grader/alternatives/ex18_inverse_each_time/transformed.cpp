// Alternative: exercise 18 with the inverse computed on each call, and A⁻¹ b subtracted after mapping v.
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    const Mat3 M = inverse(A);
    return shape->intersect(M * v - M * b, M * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(transpose(A_inv) * shape->get_normal(A_inv * (p - b)));
}

}  // namespace rt
