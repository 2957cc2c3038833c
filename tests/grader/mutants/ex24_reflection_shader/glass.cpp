// Mutant: the reflected part by reflection_shader, which finds no way out of the glass (exercise 24).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"
#include "tests/grader/right_reflectance.inc"

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    Vec3 normal = n;
    double eta = 1.0 / object.look().refractive_index;
    if (dot(n, c) < 0.0) normal = -n, eta = object.look().refractive_index;
    const double R = reflectance(dot(normal, c), eta);
    Vec3 color = R * reflection_shader(c, normal, p, scene, depth);  // MISTAKE: sees only objects it enters
    if (R < 1.0) color += (1.0 - R) * trace_from(object, p, refracted_direction(c, normal, eta), scene, depth);
    return color;
}

}  // namespace rt
