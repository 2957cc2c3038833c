// Alternative (exercises 22 to 24): the whole file as the sheet's worked solutions write it.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    const double cos_i = dot(n, c);
    const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (sin2_t > 1.0) return {0.0, 0.0, 0.0};
    const double cos_t = std::sqrt(1.0 - sin2_t);
    return (eta * cos_i - cos_t) * n - eta * c;
}

double reflectance(double cos_i, double eta) {
    const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
    if (sin2_t >= 1.0) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const double r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return (r_s * r_s + r_p * r_p) / 2.0;
}

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    Vec3 normal = n;
    double eta = 1.0 / object.look().refractive_index;
    if (dot(n, c) < 0.0) {
        normal = -n;
        eta = object.look().refractive_index;
    }
    const double R = reflectance(dot(normal, c), eta);
    const Vec3 reflected = trace_from(object, p, reflected_direction(c, normal), scene, depth);
    const Vec3 refracted = trace_from(object, p, refracted_direction(c, normal, eta), scene, depth);
    return R * reflected + (1.0 - R) * refracted;
}

}  // namespace rt
