// The shading functions: which colour does a point of an object get?
//
// This header is the contract for exercises 5, 9 and 10. The functions are
// defined in student/shading.cpp (your solution) and reference/shading.cpp
// (the teacher's), together with SceneObject::shader, which adds up the
// ambient, diffuse and mirror light (and the light of glass, sheet 12) and
// is given complete in both.
#pragma once

#include "core/glass.h"  // refraction_shader, which the given shader calls for glass (sheet 12)
#include "core/scene.h"
#include "core/vec3.h"

namespace rt {

// How many mirror reflections (and glass surfaces) in a row the renderer
// follows at most.
inline constexpr int max_recursion_depth = 5;

// Exercise 5: the brightness of diffuse (Lambert) light at a point with the
// outward unit normal n, lit from the unit direction l (pointing to the
// light). 1 when the light falls straight on, 0 when it comes from behind.
double diffuse_shader(const Vec3& l, const Vec3& n);

// Exercise 9: the mirror image c' of the direction c (pointing back where
// the ray came from) at a mirror with the unit normal n.
Vec3 reflected_direction(const Vec3& c, const Vec3& n);

// Exercise 10: the colour that the mirror at the point p shows, seen from
// the direction c (unit vector pointing back along the incoming ray), with
// the mirror's unit normal n. depth is how many further reflections may
// follow; pass it on unchanged. Black if the reflected ray meets nothing.
Vec3 reflection_shader(const Vec3& c, const Vec3& n, const Vec3& p, const Scene& scene, int depth);

}  // namespace rt
