// Alternative: the plain solution of sheet 11 (exercises 18 and 19 right), as the solution sheet writes it.
#include "core/scene_object.h"
#include "core/transformed.h"

namespace rt {

double Transformed::intersect(const Vec3& v, const Vec3& w) const {
    return shape->intersect(A_inv * (v - b), A_inv * w);
}

Vec3 Transformed::get_normal(const Vec3& p) const {
    return normalize(transpose(A_inv) * shape->get_normal(A_inv * (p - b)));
}

}  // namespace rt
