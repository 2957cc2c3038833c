// Correct alternative for exercise 9: the same formula with the scalar
// product summed in the other order, component by component.
#include <algorithm>
#include <cmath>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) { return std::max(0.0, dot(n, l)); }

Vec3 reflected_direction(const Vec3& c, const Vec3& n) {
    const double twice = 2.0 * (c.z * n.z + c.y * n.y + c.x * n.x);
    return {twice * n.x - c.x, twice * n.y - c.y, twice * n.z - c.z};
}

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 c_prime = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, c_prime);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth);
}

#include "tests/grader/given_shader.inc"

}  // namespace rt
