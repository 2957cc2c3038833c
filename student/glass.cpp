// Your solution of exercises 22, 23 and 24: glass that reflects and refracts.
// The sheet: exercises/en/12-glass.md (German: exercises/de/12-glas.md).
#include <cmath>  // std::sqrt

#include "core/glass.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt {

// Exercise 22 (Aufgabe 22) — check it with: grader 22
// c is the unit vector pointing back along the incoming ray, n the unit
// normal on c's side (n·c > 0), eta = n1 / n2 (the index of the medium the
// light comes from over the index of the one it enters). Return the unit
// direction of the refracted ray (Snell's law in vector form, as on the
// sheet), or {0.0, 0.0, 0.0} if there is none (total internal reflection).
Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta) {
    // TODO(ex22): replace this line with your code.
    return {0.0, 0.0, 0.0};  // no refracted ray: glass lets no light through
}

// Exercise 23 (Aufgabe 23) — check it with: grader 23
// cos_i is n·c, the cosine of the angle of incidence, and eta = n1 / n2.
// Return the fraction of the light that the surface reflects, by Fresnel's
// equations for unpolarised light (the average of r_s² and r_p²); 1 when
// there is no refracted ray (total internal reflection).
double reflectance(double cos_i, double eta) {
    // TODO(ex23): replace this line with your code.
    return 0.0;  // nothing reflected
}

// Exercise 24 (Aufgabe 24) — check it with: grader 24
// The glass `object` is seen at its surface point p from the direction c;
// n is its outward unit normal at p. If n·c < 0, the ray comes from inside
// the glass. Work out the normal on c's side and eta (the object's index is
// object.look().refractive_index, that of its material over that of what is
// around it), the part R that reflectance() reflects, and return
//     R * (what the reflected ray sees) + (1 - R) * (what the refracted ray sees).
// What a ray from p in the direction d sees is trace_from(object, p, d, scene, depth)
// (core/tracer.h). Pass depth on unchanged.
Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth) {
    // TODO(ex24): replace this line with your code.
    return {0.0, 0.0, 0.0};  // black: glass shows nothing yet
}

}  // namespace rt
