// Mutant: the normal turned for a ray from inside, but eta left at 1 / index (exercise 24).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"
#include "tests/grader/right_reflectance.inc"

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    const double eta = 1.0 / object.look().refractive_index;  // MISTAKE: also from inside
    const Vec3 normal = dot(n, c) < 0.0 ? -n : n;
    const double R = reflectance(dot(normal, c), eta);
    Vec3 color = R * trace_from(object, p, reflected_direction(c, normal), scene, depth);
    if (R < 1.0) color += (1.0 - R) * trace_from(object, p, refracted_direction(c, normal, eta), scene, depth);
    return color;
}

}  // namespace rt
