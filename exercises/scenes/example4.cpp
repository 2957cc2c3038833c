// Scene for exercise 8: three boxes in red, green and blue on a white floor.
#include "core/scene_registry.h"

RT_SCENE(example4, "three boxes on a white plane (exercise 8)") {
    rt::Scene scene(rt::Camera({-1.0, -3.5, 3.0}, {5.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;
    scene.add_light({1.0, -8.0, 10.0});

    const rt::Vec3 white{1.0, 1.0, 1.0};
    const rt::Vec3 red{1.0, 0.0, 0.0};
    const rt::Vec3 green{0.0, 1.0, 0.0};
    const rt::Vec3 blue{0.0, 0.0, 1.0};

    // The lower corner of each box; the upper corner is lower + edge lengths.
    const rt::Vec3 pr{6.0, -2.0, 0.0};
    const rt::Vec3 pg{5.0, -0.5, 0.0};
    const rt::Vec3 pb{4.0, 1.0, 0.0};

    scene.add(rt::Box(pr, pr + rt::Vec3{1.0, 1.0, 2.0}, {.color = red, .ambient = 0.2, .diffuse = 0.8}));
    scene.add(rt::Box(pg, pg + rt::Vec3{2.0, 1.0, 1.0}, {.color = green, .ambient = 0.2, .diffuse = 0.8}));
    scene.add(rt::Box(pb, pb + rt::Vec3{3.0, 1.0, 0.5}, {.color = blue, .ambient = 0.2, .diffuse = 0.8}));

    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = white, .ambient = 0.2, .diffuse = 0.8}));
    return scene;
}
