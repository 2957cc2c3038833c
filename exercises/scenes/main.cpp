// The course's title picture: two spheres, a box and a grey floor, two lights.
// The purple sphere and the floor are partly mirrors.
#include "core/scene_registry.h"

RT_SCENE(main, "the title picture: spheres, a box, a mirroring floor, two lights") {
    rt::Scene scene(rt::Camera({-10.0, 0.0, 2.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 1.0;
    scene.add_light({0.0, 5.0, 10.0});
    scene.add_light({-5.0, 10.0, 5.0});

    const rt::Vec3 red{1.0, 0.0, 0.0};
    scene.add(rt::Sphere({4.0, -2.0, 0.0}, 1.0, {.color = red, .ambient = 0.2, .diffuse = 0.8}));

    const rt::Vec3 purple{148.0 / 255.0, 0.0, 211.0 / 255.0};
    scene.add(rt::Sphere({6.0, 2.0, 1.0}, 2.0, {.color = purple, .ambient = 0.2, .diffuse = 0.2, .reflection = 0.6}));

    const rt::Vec3 blue{0.0, 0.0, 1.0};
    scene.add(rt::Box({-0.5, -3.0, -1.0}, {0.5, -2.0, 0.0}, {.color = blue, .ambient = 0.2, .diffuse = 0.8}));

    const rt::Vec3 gray{0.7, 0.7, 0.7};
    scene.add(rt::Plane({0.0, 0.0, 1.0}, 1.0, {.color = gray, .ambient = 0.2, .diffuse = 0.6, .reflection = 0.2}));
    return scene;
}
