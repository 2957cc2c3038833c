// Reference solution of exercises 5, 9 and 10, and the shader that adds up
// the kinds of light (given).
#include <algorithm>

#include "core/glass.h"
#include "core/shading.h"
#include "core/robust/surface.h"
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
//
// The reference version first puts the rounded hit point back onto the
// surface, and starts the mirror ray a proven distance outside it (see
// core/robust/surface.h): the shadow and mirror rays then never meet the surface they
// start on, at any scale. The student's version uses p as it comes, like the
// tutorial; at ordinary scales both give the same image.
Vec3 SceneObject::shader(const Vec3& p_in, const Vec3& c_in, const Scene& scene, int depth) const {
    const Object& look = this->look();

    // Ambient light: the object's own colour, everywhere the same.
    Vec3 color = look.ambient * look.color;
    // Without diffuse, mirror and glass light that is all: no normal is
    // needed (the chessboard of example5 is such an object).
    const bool diffuse = look.diffuse > 0.0 && !scene.lights.empty();
    const bool mirror = look.reflection > 0.0 && depth > 0;
    const bool glass = look.transparency > 0.0;
    if (!diffuse && !mirror && !glass) return color;

    const Vec3 c = normalize(c_in);  // unit vector back along the incoming ray
    // Glass can be seen from inside, by a ray on its way out: there the
    // outward normal faces away from c (seen_normal then decides for -c).
    const bool from_inside = glass && dot(get_normal(p_in), c) < 0.0;
    const Vec3 n = seen_normal(*this, p_in, from_inside ? -c : c);  // outward unit normal at p (get_normal, checked)
    const Vec3 p = surface_point(*this, p_in, n);                   // the hit point, exactly on the surface

    // From inside only the light that passes through the surface is seen.
    if (from_inside) {
        if (depth <= 0) return {0.0, 0.0, 0.0};
        return look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;
    }

    // Diffuse light from every light source that is not hidden behind an object.
    if (diffuse) {
        for (const Vec3& light : scene.lights) {
            if (!light_reaches(scene, light, p, *this)) continue;
            const Vec3 l = -normalize(p - light);  // unit vector towards the light
            color += look.diffuse * diffuse_shader(l, n) * look.color;
        }
    }

    // Mirror light: what the reflected ray sees, tinted by the object's colour.
    if (mirror) {
        const Vec3 origin = spawn_origin(*this, p, n);  // just outside the surface
        color += look.reflection * reflection_shader(c, n, origin, scene, depth - 1) * look.color;
    }

    // Glass: what it reflects and what it lets through (trace_from starts
    // each ray a proven distance beside the surface, on its own side).
    if (glass && depth > 0)
        color += look.transparency * refraction_shader(c, n, p, *this, scene, depth - 1) * look.color;
    return color;
}

}  // namespace rt
