// Scene for exercises 4 and 5: the sphere of example1, now lit by a lamp
// above it. Only diffuse light: the side away from the lamp stays black.
#include "core/scene_registry.h"

RT_SCENE(example2, "one sphere lit from above, diffuse light only (exercises 4 and 5)") {
    rt::Scene scene(rt::Camera({-1.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;

    // New: a point light source at (0, 0, 10).
    scene.add_light({0.0, 0.0, 10.0});

    // No ambient light at all, only diffuse light.
    scene.add(rt::Sphere({5.0, 0.0, 1.0}, 1.0, {.ambient = 0.0, .diffuse = 1.0}));
    return scene;
}
