// Mutant: Snell's law with 1 / eta (exercise 22).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const double ratio = 1.0 / eta;  // MISTAKE: n2 / n1
    const double cos_i = dot(n, c);
    const double k = 1.0 - ratio * ratio * (1.0 - cos_i * cos_i);
    if (k < 0.0) return {0.0, 0.0, 0.0};
    return -ratio * c + (ratio * cos_i - std::sqrt(k)) * n;
}

#include "tests/grader/right_reflectance.inc"
#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
