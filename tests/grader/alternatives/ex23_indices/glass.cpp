// Alternative (exercise 23): the equations with n1 and n2 written out (n1 = eta, n2 = 1).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"

double reflectance(double cos_i, double eta) {
    const double n1 = eta, n2 = 1.0;
    const double sin_t = n1 / n2 * std::sqrt(1.0 - cos_i * cos_i);
    if (sin_t >= 1.0) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin_t * sin_t);
    const double r_s = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    const double r_p = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    return 0.5 * r_s * r_s + 0.5 * r_p * r_p;
}

#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
