// Scene for exercise 7: a red sphere on a green floor, the plane z = 0.
#include "core/scene_registry.h"

RT_SCENE(example3, "a red sphere on a green plane (exercise 7)") {
    rt::Scene scene(rt::Camera({-1.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;
    scene.add_light({0.0, 0.0, 10.0});

    scene.add(rt::Sphere({5.0, 0.0, 1.0}, 1.0, {.ambient = 0.2, .diffuse = 0.8}));

    // The colour green as an RGB vector.
    const rt::Vec3 green{0.0, 1.0, 0.0};

    // The xy-plane: normal n = (0, 0, 1) and d = 0 in n·x + d = 0.
    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = green, .ambient = 0.2, .diffuse = 0.8}));
    return scene;
}
