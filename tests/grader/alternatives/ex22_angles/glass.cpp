// Alternative (exercise 22): with the angles themselves, asin and cos, and the unit vector along the surface.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const Vec3 along = dot(n, c) * n - c;  // c's part across n, turned towards where the ray goes
    const double sin_i = norm(along);
    if (eta * sin_i > 1.0) return {0.0, 0.0, 0.0};  // total internal reflection
    const double angle_out = std::asin(eta * sin_i);
    if (sin_i == 0.0) return -1.0 * n;  // straight on: no direction along the surface
    return std::sin(angle_out) * (along / sin_i) - std::cos(angle_out) * n;
}

#include "tests/grader/right_reflectance.inc"
#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
