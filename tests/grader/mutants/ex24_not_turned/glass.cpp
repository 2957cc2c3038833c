// Mutant: a ray from inside handled as one from outside (exercise 24).
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"
#include "tests/grader/right_reflectance.inc"

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    const double eta = 1.0 / object.look().refractive_index;  // MISTAKE: n and eta the same from inside
    const double R = reflectance(dot(n, c), eta);
    Vec3 color = R * trace_from(object, p, reflected_direction(c, n), scene, depth);
    if (R < 1.0) color += (1.0 - R) * trace_from(object, p, refracted_direction(c, n, eta), scene, depth);
    return color;
}

}  // namespace rt
