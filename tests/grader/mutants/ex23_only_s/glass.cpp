// Mutant: only the s-polarised part (exercise 23).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"

double reflectance(double cos_i, double eta) {
    const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if (k <= 0.0) return 1.0;
    const double cos_t = std::sqrt(k);
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return r_s * r_s;  // MISTAKE: r_p forgotten
}

#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
