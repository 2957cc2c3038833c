#include "core/tracer.h"

#include <functional>

#include "core/accel.h"

namespace rt {

Obstacle nearest_obstacle(const Scene& scene, const Vec3& v, const Vec3& w) {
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
    // through if the first object it meets is `self`, at t = 1 up to rounding.
    // Asking `self` first settles the points on its far side at once (the
    // ray enters `self` before p); only then are the other objects asked.
    const Vec3 w = p - light;
    const double t = self.intersect(light, w);
    return t + 1e-10 > 1.0 && is_nearest(scene, light, w, self, t);
}

}  // namespace rt
