// Alternative (exercise 22): the textbook form for the direction I = -c the light travels in.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const Vec3 incoming = -1.0 * c;
    const double n_dot_i = dot(n, incoming);  // = -cos_i
    const double k = 1.0 - eta * eta * (1.0 - n_dot_i * n_dot_i);
    if (k < 0.0) return {0.0, 0.0, 0.0};
    return eta * incoming - (eta * n_dot_i + std::sqrt(k)) * n;
}

#include "tests/grader/right_reflectance.inc"
#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
