// The tracer without any shortcut, written out here for the tests to
// compare with: one thread, every object asked for every ray (no tree, no
// any-hit), a shadow ray to every light from every point (also where
// diffuse == 0), a mirror ray at every point (also where reflection == 0,
// weighted 0), the exposure curve computed as the renderer does.
//
// It follows the shader of the course step by step, so any shortcut of the
// real renderer that changed a single 8-bit value shows up against it.
#pragma once

#include <string>

#include "core/image.h"
#include "core/renderer.h"
#include "core/scene.h"
#include "core/scene_registry.h"
#include "core/shading.h"
#include "core/tracer.h"

namespace rt::test {

// The plain scan of the course (the list order decides ties).
inline Obstacle scan(const Scene& scene, const Vec3& v, const Vec3& w) {
    Obstacle nearest;
    for (const SceneObject& object : scene.objects) {
        const double t = object.intersect(v, w);
        if (t < nearest.t) nearest = {&object, t};
    }
    return nearest;
}

inline Vec3 plain_shade(const Scene& scene, const SceneObject& object, const Vec3& p, const Vec3& c_in, int depth) {
    const Object& look = object.look();
    const Vec3 c = normalize(c_in);
    const Vec3 n = object.get_normal(p);
    Vec3 color = look.ambient * look.color;
    for (const Vec3& light : scene.lights) {
        // Called outside render(): light_reaches uses the plain nearest-hit rule.
        if (!light_reaches(scene, light, p, object)) continue;
        const Vec3 l = -normalize(p - light);
        color += look.diffuse * diffuse_shader(l, n) * look.color;
    }
    if (depth > 0) {
        const Vec3 r = reflected_direction(c, n);
        const Obstacle hit = scan(scene, p, r);
        const Vec3 seen = hit ? plain_shade(scene, *hit.object, p + hit.t * r, -r, depth - 1) : Vec3{0, 0, 0};
        color += look.reflection * seen * look.color;
    }
    return color;
}

inline Image plain_render(const Scene& scene) {
    Image image(scene.camera.pixels_x(), scene.camera.pixels_y());
    for (int i = 0; i < image.height; ++i)
        for (int j = 0; j < image.width; ++j) {
            const Ray ray = scene.camera.ray(i, j);
            const Obstacle hit = scan(scene, ray.v, ray.w);
            Vec3 color{0, 0, 0};
            if (hit) color = plain_shade(scene, *hit.object, ray.v + hit.t * ray.w, -ray.w, max_recursion_depth);
            if (scene.photo_exposure > 0.0)
                color = {1.0 - std::exp(-color.x * scene.photo_exposure), 1.0 - std::exp(-color.y * scene.photo_exposure),
                         1.0 - std::exp(-color.z * scene.photo_exposure)};
            std::uint8_t* out = image.pixel(i, j);
            out[0] = to_8bit(color.x), out[1] = to_8bit(color.y), out[2] = to_8bit(color.z);
        }
    return image;
}

// The number of pixels in which two images of the same size differ.
inline long long differing_pixels(const Image& a, const Image& b) {
    long long n = 0;
    for (std::size_t k = 0; k < a.rgb.size(); k += 3)
        if (a.rgb[k] != b.rgb[k] || a.rgb[k + 1] != b.rgb[k + 1] || a.rgb[k + 2] != b.rgb[k + 2]) ++n;
    return n;
}

inline Scene scene_at(const std::string& name, int width, int height, SceneParams params = {}) {
    const SceneInfo* info = find_scene(name);
    if (info == nullptr) throw std::runtime_error("no scene " + name);
    Scene scene = info->make(params);
    scene.camera = scene.camera.with_resolution(width, height);
    return scene;
}

}  // namespace rt::test
