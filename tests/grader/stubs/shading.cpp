// Your solution of exercises 5, 9 and 10, and the shader that adds up the
// three kinds of light (given: read it, it calls your functions).
// The sheets: exercises/en/04-light.md and exercises/en/07-mirror.md
// (German: exercises/de/04-licht.md and exercises/de/07-spiegel.md).
#include <algorithm>  // std::max

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

// Exercise 5 (Aufgabe 5) — check it with: grader 5
// l is the unit vector from the point towards the light, n the outward unit
// normal at the point. Return the brightness of the diffuse light there:
// 1 when the light falls straight onto the surface, less when it falls at an
// angle, and 0 (never less) when it comes from behind the surface.
double diffuse_shader(const Vec3& l, const Vec3& n) {
    // TODO(ex05): replace this line with your code.
    return 0.0;  // no diffuse light: objects show only their ambient colour
}

// Exercise 9 (Aufgabe 9) — check it with: grader 9
// c is the unit vector pointing back along the incoming ray, n the unit
// normal of the mirror. Return the direction c' of the reflected ray: the
// mirror image of c, so that c, n and c' lie in one plane and the angle
// between n and c' equals the angle between n and c.
Vec3 reflected_direction(const Vec3& c, const Vec3& n) {
    // TODO(ex09): replace this line with your code.
    return {0.0, 0.0, 0.0};
}

// Exercise 10 (Aufgabe 10) — check it with: grader 10
// The mirror at the point p, with unit normal n, is seen from the direction c.
// Return the colour the mirror shows there: follow the reflected ray
// p + t*c' (use reflected_direction) to the nearest object with
// nearest_obstacle(scene, p, c_prime), and return that object's colour at
// the hit point: hit.object->shader(point, -c_prime, scene, depth).
// Pass depth on unchanged. If the reflected ray meets nothing (!hit), return
// black, {0.0, 0.0, 0.0}.
Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth) {
    // TODO(ex10): replace this line with your code.
    return {0.0, 0.0, 0.0};  // black: mirrors stay dark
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
            if (!light_reaches(scene, light, p, *this)) continue;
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
