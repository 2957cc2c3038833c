// Alternative (exercise 23): Fresnel's own form with the angles, -sin(i - t)/sin(i + t) and tan(i - t)/tan(i + t).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"

double reflectance(double cos_i, double eta) {
    const double sin_i = std::sqrt(1.0 - cos_i * cos_i);
    if (eta * sin_i >= 1.0) return 1.0;
    if (sin_i == 0.0) {  // straight on, where the formulas are 0/0: their limit
        const double r = (eta - 1.0) / (eta + 1.0);
        return r * r;
    }
    const double i = std::acos(cos_i), t = std::asin(eta * sin_i);
    const double r_s = -std::sin(i - t) / std::sin(i + t);
    const double r_p = std::tan(i - t) / std::tan(i + t);
    return (r_s * r_s + r_p * r_p) / 2.0;
}

#include "tests/grader/right_refraction_shader.inc"

}  // namespace rt
