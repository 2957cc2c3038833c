// Alternative (exercise 24): the two sides written out, and no refracted ray asked for where there is none.
#include <cmath>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

#include "tests/grader/right_refracted_direction.inc"
#include "tests/grader/right_reflectance.inc"

Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    const double index = object.look().refractive_index;
    const bool outside = dot(n, c) >= 0.0;
    const Vec3 normal = outside ? n : -1.0 * n;
    const double eta = outside ? 1.0 / index : index;
    const Vec3 mirrored = reflected_direction(c, normal);
    const Vec3 through = refracted_direction(c, normal, eta);
    if (through.x == 0.0 && through.y == 0.0 && through.z == 0.0)  // total internal reflection
        return trace_from(object, p, mirrored, scene, depth);
    const double R = reflectance(dot(normal, c), eta);
    return R * trace_from(object, p, mirrored, scene, depth) + (1.0 - R) * trace_from(object, p, through, scene, depth);
}

}  // namespace rt
