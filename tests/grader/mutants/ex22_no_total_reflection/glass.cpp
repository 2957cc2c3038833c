// Mutant: no test for total internal reflection (exercise 22): NaN beyond the critical angle.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = dot(n, c);
    const double cos_t = std::sqrt(1.0 - eta * eta * (1.0 - cos_i * cos_i));  // MISTAKE: may be the root of a negative number
    return -eta * c + (eta * cos_i - cos_t) * n;
}

#include "tests/grader/right_reflectance.inc"
#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
