// Mutant: the textbook formula for the incoming direction I, given c = -I (exercise 22).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = -dot(n, c);  // MISTAKE: c points back, not along the ray
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k < 0.0) return {0.0, 0.0, 0.0};
    return eta * c + (eta * cos_i - std::sqrt(k)) * n;
}

#include "tests/grader/right_reflectance.inc"
#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
