#include "core/tracer.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/fast/accel.h"
#include "core/fast/bounds.h"
#include "core/grid.h"
#include "core/robust/surface.h"

namespace rt {

Obstacle nearest_obstacle(const Scene& scene, const Vec3& v, const Vec3& w) {
    if (const Grid* grid = grid_for(scene)) return grid_nearest(*grid, scene, v, w);  // render --grid (sheet 13)
    if (const Accel* accel = accel_for(scene)) return accel->nearest(v, w);
    Obstacle nearest;
    for (const SceneObject& object : scene.objects) {
        const double t = object.intersect(v, w);
        if (t < nearest.t) {  // strictly smaller: on a tie the earlier object stays
            nearest.t = t;
            nearest.object = &object;
        }
    }
    return nearest;
}

bool is_nearest(const Scene& scene, const Vec3& v, const Vec3& w, const SceneObject& self, double t_self) {
    // An object outside the list can never be the nearest obstacle.
    const SceneObject* begin = scene.objects.data();
    const std::less<const SceneObject*> less;
    if (less(&self, begin) || !less(&self, begin + scene.objects.size())) return false;
    if (const Accel* accel = accel_for(scene)) return accel->is_nearest(v, w, self, t_self);
    const Obstacle first = nearest_obstacle(scene, v, w);
    return first.object == &self && first.t == t_self;
}

bool light_reaches(const Scene& scene, const Vec3& light, const Vec3& p, const SceneObject& self) {
    // The ray light + t*(p - light) reaches p at t = 1. The light gets
    // through if p's surface faces the light and no object lies in between.
    //
    // "In between" needs a tolerance, because p and every t are rounded. The
    // tutorial's absolute one, t + 1e-10 > 1, gives false shadows once the
    // scene is large or far from the origin (a far light, a huge ground
    // sphere, a translated plane). Here a hit blocks the light only if it
    // lies in front of p's tangent plane by more than the rounding error of
    // the coordinates involved: (1 - t) n·(light - p) is that height. The
    // bound, 64 units of roundoff of the largest coordinate of the light, of
    // p and of the objects, is what pbrt-v4 and Ray Tracing Gems (ch. 6) use
    // to offset secondary rays; the stress tests (tests/numerics) check it.
    // p must lie on `self` up to that error (the reference shader puts it back
    // onto the surface first).
    const Vec3 n = self.get_normal(p);
    const double facing = dot(n, light - p);  // > 0: the light is on the outer side of the surface at p
    if (!(facing > 0.0)) return false;        // (also when n is NaN or zero)
    const Vec3 w = p - light;

    // The common case first, with an any-hit search that stops at the first
    // object in the way: `self` is the nearest obstacle and meets the ray at
    // p (t = 1 up to 1e-10). Then the rule below says "lit" as well.
    const double t_self = self.intersect(light, w);
    if ((t_self >= 1.0 || 1.0 - t_self < 1e-10) && is_nearest(scene, light, w, self, t_self)) return true;

    const Obstacle first = nearest_obstacle(scene, light, w);
    if (!first || !(first.t < 1.0)) return true;  // nothing in front of p
    // For a hit on `self` the tutorial's own tolerance, 1e-10 of the way from
    // the light, is enough: a surface facing the light cannot shadow itself
    // (every shape is convex), so such a hit is rounding, and at ordinary
    // scales 1e-10 covers the rounding of the plain formulas a student writes
    // (their images match the reference's). The common case, decided at once.
    if (first.object == &self && 1.0 - first.t < 1e-10) return true;

    // The size of the numbers involved: the coordinates of the light and of
    // p, and those that describe the two objects (core/robust/surface.h).
    const double size = std::max({max_abs(light), max_abs(p), coordinate_scale(self), coordinate_scale(*first.object)});
    const double bound = 64.0 * (std::numeric_limits<double>::epsilon() / 2.0) * size;
    // Beyond 1e-10, and for another object close in front of p (a real
    // contact shadow), the bound decides.
    return !((1.0 - first.t) * facing > bound);
}

namespace {

// Where the ray v + t*w leaves the transparent object `glass` if v lies
// inside it; rt::inf if v does not (or the object has no bounds).
double leaving_distance(const SceneObject& glass, const Vec3& v, const Vec3& w) {
    const std::optional<Bounds> box = bounds_of(glass);
    if (!box || !is_finite(v) || !is_finite(w)) return inf;
    // Beyond the object's bounds: where the ray leaves the bounding box (the
    // slab test, core/grid.h), plus the box's diagonal, so that F is well
    // outside it. (No fixed length is added: the exit t = T - s keeps its
    // digits only if T is of the object's size, at every scale of the scene.)
    double t_in, t_far;
    if (!ray_through_box(*box, v, w, t_in, t_far)) return inf;          // beside the box: not inside
    if (!(t_in <= 0.0 && t_far >= 0.0) || !std::isfinite(t_far)) return inf;  // v is not inside the box
    const double T = t_far + norm(box->size()) / norm(w);
    const Vec3 far = v + T * w;
    // The turned-round ray enters the object at F - s*w = v + (T - s)*w: the
    // exit, if it lies ahead of v. And v is inside only if the ray does not
    // enter the object itself (a convex object is entered once at most).
    const double s = glass.intersect(far, -w);
    if (!(s < T)) return inf;
    if (glass.intersect(v, w) != inf) return inf;
    return T - s;
}

}  // namespace

Obstacle next_surface(const Scene& scene, const Vec3& v, const Vec3& w) {
    Obstacle next = nearest_obstacle(scene, v, w);
    for (const SceneObject& object : scene.objects) {
        if (!(object.look().transparency > 0.0)) continue;
        const double t = leaving_distance(object, v, w);
        if (t < next.t) next = {&object, t};
    }
    return next;
}

Vec3 trace_from(const SceneObject& surface, const Vec3& p, const Vec3& w, const Scene& scene, int depth) {
    // No direction (total internal reflection, a stub): nothing is seen.
    if (!(dot(w, w) > 0.0) || !is_finite(w)) return {0.0, 0.0, 0.0};
    // Start a proven distance beside the surface (core/robust/surface.h), on
    // w's side, so that the ray does not meet the surface it starts on. The
    // point is put back onto the surface first: a hit point computed with
    // the plain formulas may lie further off it than that distance, and a
    // ray that starts on the wrong side would meet its own surface again.
    const Vec3 n = surface.get_normal(p);
    const Vec3 on_surface = surface_point(surface, p, n);
    const Vec3 origin = spawn_origin(surface, on_surface, dot(n, w) < 0.0 ? -n : n);
    const Obstacle hit = next_surface(scene, origin, w);
    if (!hit) return {0.0, 0.0, 0.0};
    return hit.object->shader(origin + hit.t * w, -w, scene, depth);
}

}  // namespace rt
