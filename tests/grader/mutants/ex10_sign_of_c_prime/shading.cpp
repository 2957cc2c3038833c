// Mutant of exercise 10: hands c' to the next shader, where it wants -c'.
#include <algorithm>
#include <cmath>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) { return std::max(0.0, dot(n, l)); }

Vec3 reflected_direction(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 c_prime = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, c_prime);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(p + hit.t * c_prime, c_prime, scene, depth);
}

#include "tests/grader/given_shader.inc"

}  // namespace rt
