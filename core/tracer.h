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
// without asking the objects the ray cannot reach; with render --grid your
// grid of sheet 13 does, core/grid.h.)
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

// ---- glass (sheet 12) ----------------------------------------------------------
// A ray inside a glass object meets the object's surface from inside, which
// intersect() does not report: it finds only where a ray enters an object
// from outside (exercises 2 and 7). The way out is found by turning the ray
// round: from a point F beyond the object's bounds, the ray F - s*w comes
// back and *enters* the object exactly where the original ray leaves it.
// So the student's own intersect() answers this question too, and the
// outside-only rule stays as it is.

// The first surface the ray v + t*w meets: where it enters an object
// (nearest_obstacle), or where it leaves a transparent object it is inside,
// whichever comes first. For a scene without transparent objects this is
// nearest_obstacle.
Obstacle next_surface(const Scene& scene, const Vec3& v, const Vec3& w);

// The colour that a ray starting at the point p on the surface of `surface`
// in the direction w sees: it starts just beside the surface, on the side w
// points to (outside or inside), meets the next surface (next_surface) and
// asks that object's shader, with this depth; black if it meets nothing.
Vec3 trace_from(const SceneObject& surface, const Vec3& p, const Vec3& w, const Scene& scene, int depth);

}  // namespace rt
