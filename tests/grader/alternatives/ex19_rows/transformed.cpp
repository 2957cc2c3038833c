// Alternative: exercise 19 with (A⁻¹)ᵀ n as the combination of the rows of A⁻¹, and as the inverse of Aᵀ for the point.
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    const Vec3 n = shape->get_normal(inverse(A) * (p - b));
    return normalize(n.x * A_inv.row[0] + n.y * A_inv.row[1] + n.z * A_inv.row[2]);  // = transpose(A_inv) * n
}

}  // namespace rt
