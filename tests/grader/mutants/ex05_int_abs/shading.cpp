// Mutant of exercise 5: max(0, n·l) through C's abs(), the one for whole
// numbers: abs(x) of a double without std:: turns it into an int first.
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

double diffuse_shader(const Vec3& l, const Vec3& n) {
    const double c = dot(n, l);
    return c > 0.0 ? ::abs(int(c)) : 0.0;  // as abs(c) with C's int abs() does
}

Vec3 reflected_direction(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 c_prime = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, c_prime);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth);
}

#include "tests/grader/given_shader.inc"

}  // namespace rt
