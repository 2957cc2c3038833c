#include "core/scene.h"

#include <cmath>
#include <variant>

#include "core/error.h"
#include "core/fast/bounds.h"

namespace rt {

Scene& Scene::add(const SceneObject& object) {
    // A ray inside a transparent object finds its way out by coming back from
    // beyond the object's bounds (tracer.cpp): a plane has no such bounds.
    if (object.look().transparency > 0.0 && !bounds_of(object))
        throw SceneError("Scene: a plane cannot be transparent (it has no inside); use a thin box for a window");
    objects.push_back(object);
    return *this;
}

Scene& Scene::add_light(const Vec3& position) {
    if (!is_finite(position)) throw SceneError("Scene: a light position must be finite");
    lights.push_back(position);
    return *this;
}

namespace {

struct Transformer {
    double s;
    Vec3 o;

    Vec3 point(const Vec3& x) const { return s * x + o; }

    SceneObject operator()(const Sphere& sphere) const {
        return Sphere(point(sphere.m), s * sphere.r, sphere);
    }
    SceneObject operator()(const Plane& plane) const {
        // n·x + d = 0 with x = (y - o)/s  <=>  n·y + (s*d - n·o) = 0
        return Plane(plane.n, s * plane.d - dot(plane.n, o), plane);
    }
    SceneObject operator()(const Box& box) const {
        return Box(point(box.lower), point(box.upper), box);
    }
    SceneObject operator()(const Cylinder& c) const {
        return Cylinder(point(c.c), c.a, s * c.r, s * c.h0, s * c.h1, c);  // heights are lengths along a
    }
    SceneObject operator()(const Cone& c) const {
        return Cone(point(c.apex), c.a, c.angle, s * c.height, c);  // angles do not change
    }
    SceneObject operator()(const Transformed& t) const {
        // s (A x + b) + o = A (s x) + (s b + o): the shape scaled, the shift moved.
        const SceneObject scaled = std::visit(Transformer{s, {0.0, 0.0, 0.0}}, t.shape->shape());
        return Transformed(scaled, t.A, point(t.b));
    }
};

}  // namespace

Scene transformed(const Scene& scene, double scale, const Vec3& offset) {
    if (!(scale > 0.0) || !std::isfinite(scale) || !is_finite(offset))
        throw SceneError("the scale must be a finite number > 0 and the offset finite");
    const Transformer t{scale, offset};
    const Camera& c = scene.camera;
    Scene result(Camera(t.point(c.position()), t.point(c.look_at()), c.angle(), c.pixels_x(), c.pixels_y()));
    result.photo_exposure = scene.photo_exposure;
    for (const Vec3& light : scene.lights) result.add_light(t.point(light));
    for (const SceneObject& object : scene.objects) result.add(std::visit(t, object.shape()));
    return result;
}

}  // namespace rt
