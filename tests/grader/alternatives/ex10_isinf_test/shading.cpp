// Correct alternative for exercise 10: tests the distance for infinity
// instead of the object, and adds the point in another order.
#include <algorithm>
#include <cmath>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) { return std::max(0.0, dot(n, l)); }

Vec3 reflected_direction(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 direction = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, direction);
    if (std::isinf(hit.t)) return {};
    const Vec3 point = direction * hit.t + p;
    return hit.object->shader(point, -1.0 * direction, scene, depth);
}

#include "tests/grader/given_shader.inc"

}  // namespace rt
