// Fault: reflection_shader marks "the reflected ray saw nothing" with NaN
// ("no value") instead of black: NaN colours wherever a mirror shows the sky.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) { return std::max(0.0, dot(n, l)); }

Vec3 reflected_direction(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 c_prime = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, c_prime);
    const double nothing = std::numeric_limits<double>::quiet_NaN();
    if (!hit) return {nothing, nothing, nothing};
    return hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth);
}

#include "tests/grader/given_shader.inc"

}  // namespace rt
