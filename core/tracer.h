// The nearest-obstacle search: which object does a ray meet first?
#pragma once

#include "core/scene.h"
#include "core/vec3.h"

namespace rt {

// The answer of the search: the object hit first and the ray parameter t of
// the hit point v + t*w. When the ray meets nothing: object == nullptr and
// t == rt::inf.
struct Obstacle {
    const SceneObject* object = nullptr;
    double t = inf;

    explicit operator bool() const { return object != nullptr; }
};

// Asks every object of the scene for its intersect(v, w) and keeps the
// smallest t. On a tie the object that comes first in the list wins.
// (During render() a prepared scene, core/fast/accel.h, gives the same answer
// without asking the objects the ray cannot reach.)
Obstacle nearest_obstacle(const Scene& scene, const Vec3& v, const Vec3& w);

// Given t_self = self.intersect(v, w): is `self` the nearest obstacle on the
// ray, i.e. is nearest_obstacle(scene, v, w) == {&self, t_self}? The same
// answer, but found faster: it stops at the first object in front of `self`.
bool is_nearest(const Scene& scene, const Vec3& v, const Vec3& w, const SceneObject& self, double t_self);

// The shadow test: does the light at `light` reach the point p on the object
// `self`? It does if p's surface faces the light and the ray from the light
// towards p (t = 1 at p) meets no object clearly before p. "Clearly" allows
// for rounding, with a tolerance that grows with the size of the coordinates
// (see tracer.cpp), so that shadows stay right at every scale.
bool light_reaches(const Scene& scene, const Vec3& light, const Vec3& p, const SceneObject& self);

}  // namespace rt
