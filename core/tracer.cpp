#include "core/tracer.h"

namespace rt {

Obstacle nearest_obstacle(const Scene& scene, const Vec3& v, const Vec3& w) {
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

bool light_reaches(const Scene& scene, const Vec3& light, const Vec3& p, const SceneObject& self) {
    // The ray light + t*(p - light) reaches p at t = 1. The light gets
    // through if the first object it meets is `self`, at t = 1 up to rounding.
    const Obstacle first = nearest_obstacle(scene, light, p - light);
    return first.object == &self && first.t + 1e-10 > 1.0;
}

}  // namespace rt
