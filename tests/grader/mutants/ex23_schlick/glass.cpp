// Mutant: Schlick's approximation, done right, where Fresnel's equations are asked for (exercise 23).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"

double reflectance(double cos_i, double eta) {
    const double r0 = ((1.0 - eta) / (1.0 + eta)) * ((1.0 - eta) / (1.0 + eta));
    double cos = cos_i;
    if (eta > 1.0) {  // out of the denser medium: the angle on the thinner side
        const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
        if (k <= 0.0) return 1.0;
        cos = std::sqrt(k);
    }
    return r0 + (1.0 - r0) * std::pow(1.0 - cos, 5.0);  // MISTAKE: an approximation
}

#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
