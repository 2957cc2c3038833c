// The tutorial's shaders, and (RT_TUTORIAL_SHADOW_TEST) its shadow test with the
// absolute t + 1e-10 > 1; without it, what a student's solution of the
// exercises does with the engine's shadow test.
// A third definition of the contract (rt_naive, rt_naive_student): for the
// numerical bench (bench/numerics), tests/numerics and the grader's self-test
// of its robustness lesson; never into render or a student's grader.
#include <algorithm>

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

// Exercise 5. Lambert's law: the light a surface receives is proportional to
// cos(angle between n and l) = n·l for unit vectors; light from behind the
// surface (n·l < 0) does not light it at all.
double diffuse_shader(const Vec3& l, const Vec3& n) { return std::max(0.0, dot(n, l)); }

// Exercise 9. c and its mirror image c' have the same component along n,
// (n·c) n, and opposite components across it: c' = 2 (n·c) n - c.
Vec3 reflected_direction(const Vec3& c, const Vec3& n) { return 2.0 * dot(n, c) * n - c; }

// Exercise 10. Follow the reflected ray p + t*c' to the next object and ask
// that object's shader for its colour there; black if the ray escapes.
Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    const Vec3 c_prime = reflected_direction(c, n);
    const Obstacle hit = nearest_obstacle(scene, p, c_prime);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(p + hit.t * c_prime, -c_prime, scene, depth);
}

// Given (not an exercise): the colour of this object at the point p, seen
// from the direction c, as the weighted sum of ambient, diffuse and mirror light.
Vec3 SceneObject::shader(const Vec3& p, const Vec3& c_in, const Scene& scene, int depth) const {
    const Object& look = this->look();
    const Vec3 c = normalize(c_in);  // unit vector back along the incoming ray
    const Vec3 n = get_normal(p);    // outward unit normal at p

    // Glass seen from inside (a ray on its way out, sheet 12): only the light
    // that passes through its surface.
    if (look.transparency > 0.0 && dot(n, c) < 0.0) {
        if (depth <= 0) return {0.0, 0.0, 0.0};
        return look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;
    }

    // Ambient light: the object's own colour, everywhere the same.
    Vec3 color = look.ambient * look.color;

    // Diffuse light from every light source that is not hidden behind an object.
    if (look.diffuse > 0.0) {
        for (const Vec3& light : scene.lights) {
#ifdef RT_TUTORIAL_SHADOW_TEST
            // The tutorial's test: the first object the light meets is this
            // one, at t = 1 up to an absolute 1e-10.
            const Obstacle first = nearest_obstacle(scene, light, p - light);
            if (!(first.object == this && first.t + 1e-10 > 1.0)) continue;
#else
            // What a student's build does: the engine's shadow test.
            if (!light_reaches(scene, light, p, *this)) continue;
#endif
            const Vec3 l = -normalize(p - light);  // unit vector towards the light
            color += look.diffuse * diffuse_shader(l, n) * look.color;
        }
    }

    // Mirror light: what the reflected ray sees, tinted by the object's colour.
    if (look.reflection > 0.0 && depth > 0)
        color += look.reflection * reflection_shader(c, n, p, scene, depth - 1) * look.color;

    // Glass (sheet 12): what it reflects and what it lets through.
    if (look.transparency > 0.0 && depth > 0)
        color += look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;

    return color;
}

}  // namespace rt
