// Mutant: no test for total internal reflection (exercise 23): NaN beyond the critical angle.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"

double reflectance(double cos_i, double eta) {
    const double cos_t = std::sqrt(1.0 - eta * eta * (1.0 - cos_i * cos_i));  // MISTAKE: may be NaN
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return (r_s * r_s + r_p * r_p) / 2.0;
}

#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
