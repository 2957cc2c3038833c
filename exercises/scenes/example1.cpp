// Scene for exercise 2: one red sphere seen head-on, without any light.
// With a working Sphere::intersect it shows as a flat red disc.
#include "core/scene_registry.h"

RT_SCENE(example1, "one red sphere, no light (exercise 2)") {
    // The camera stands at (-1, 0, 1) and looks along the x-axis towards
    // (0, 0, 1); it sees 0.25*pi = 45 degrees from left to right.
    rt::Scene scene(rt::Camera({-1.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;

    // A sphere around (5, 0, 1) with radius 1, in the default look: red, ambient 1.
    scene.add(rt::Sphere({5.0, 0.0, 1.0}, 1.0));
    return scene;
}
