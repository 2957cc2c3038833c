// The sphere of example2 with some ambient light: the tutorial's figure for
// "ambient 0.2, diffuse 0.8" (sheet 4). Not graded; it shows what the two
// weights of the shader do once exercises 4 and 5 are solved. example2 itself
// stays as it is, because the grader compares it with its reference picture.
#include "core/scene_registry.h"

RT_SCENE(example2_ambient, "example2 with ambient 0.2 and diffuse 0.8: the dark side gets some of the sphere's colour (sheet 4)") {
    rt::Scene scene(rt::Camera({-1.0, 0.0, 1.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;
    scene.add_light({0.0, 0.0, 10.0});

    // The only change against example2: a fifth of the colour everywhere,
    // four fifths where the lamp shines.
    scene.add(rt::Sphere({5.0, 0.0, 1.0}, 1.0, {.ambient = 0.2, .diffuse = 0.8}));
    return scene;
}
