// Glass: light that passes through an object and bends at its surface.
//
// This header is the contract for exercises 22, 23 and 24 (sheet 12). The
// functions are defined in student/glass.cpp (your solution) and
// reference/glass.cpp (the teacher's). The given shader in shading.cpp calls
// refraction_shader for every object whose transparency is > 0.
//
// The directions follow sheet 7's convention: c is the unit vector pointing
// back along the incoming ray (towards where the light goes), and n is the
// unit normal of the surface on c's side (n·c > 0). eta is the ratio n1 / n2
// of the refractive indices: n1 of the medium the light comes from (the side
// of c), n2 of the one it enters.
#pragma once

#include "core/scene.h"
#include "core/vec3.h"

namespace rt {

// Exercise 22: the direction of the refracted ray by Snell's law,
// sin(angle out) = eta * sin(angle in), as a unit vector pointing into the
// second medium. The zero vector {0, 0, 0} when there is no refracted ray
// (total internal reflection: eta * sin(angle in) > 1).
Vec3 refracted_direction(const Vec3& c, const Vec3& n, double eta);

// Exercise 23: the fraction of the light that the surface reflects, by
// Fresnel's equations for unpolarised light; cos_i = n·c is the cosine of
// the angle of incidence (between 0 and 1). 1 under total internal
// reflection; the rest, 1 - reflectance, passes through.
double reflectance(double cos_i, double eta);

// Exercise 24: the colour that the glass `object` shows at its surface
// point p, seen from the direction c, with the object's outward unit normal
// n there. c may come from inside (a ray on its way out: n·c < 0); then the
// light goes the other way through the surface. The colour is what the
// reflected and the refracted ray see (trace_from in core/tracer.h), in the
// proportion reflectance : 1 - reflectance. depth is how many more
// surfaces a ray may meet; pass it on unchanged.
Vec3 refraction_shader(const Vec3& c, const Vec3& n, const Vec3& p, const SceneObject& object, const Scene& scene,
                       int depth);

}  // namespace rt
