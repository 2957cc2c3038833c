// Scene for exercises 12 to 16 (sheet 10): two cylinders and two cones on a
// floor that mirrors a little, lit by two lamps, so that the curved sides,
// the lids, the base of a cone and their shadows all show.
#include "core/scene_registry.h"

RT_SCENE(cylinder_cone, "two cylinders and two cones on a mirroring floor (exercises 12 to 16)") {
    rt::Scene scene(rt::Camera({-1.0, -3.5, 3.0}, {5.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;
    scene.add_light({1.0, -8.0, 10.0});
    scene.add_light({-2.0, 4.0, 6.0});

    const rt::Object red{.color = {0.9, 0.1, 0.1}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object green{.color = {0.1, 0.8, 0.2}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object blue{.color = {0.2, 0.3, 1.0}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object yellow{.color = {1.0, 0.85, 0.1}, .ambient = 0.2, .diffuse = 0.8};

    // An upright cylinder standing on the floor: axis through (6, -1.6, 0)
    // along z, radius 0.6, from height 0 to 1.8.
    scene.add(rt::Cylinder({6.0, -1.6, 0.0}, {0.0, 0.0, 1.0}, 0.6, 0.0, 1.8, red));
    // A cylinder lying on the floor: its axis is horizontal at the height of
    // its radius, turned 30 degrees out of the x direction.
    scene.add(rt::Cylinder({4.2, 0.9, 0.45}, {0.866, -0.5, 0.0}, 0.45, -0.9, 0.9, green));
    // A cone standing on its base: the tip at the top, the axis pointing down.
    scene.add(rt::Cone({6.6, 1.0, 2.4}, {0.0, 0.0, -1.0}, 0.4, 2.4, blue));
    // A cone lying on its side, the tip towards the camera: its axis rises
    // from the tip by its own half-angle, so that one line of its side rests
    // on the floor.
    scene.add(rt::Cone({3.2, -1.4, 0.0}, {0.906, -0.174, 0.386}, 0.4, 1.3, yellow));

    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = {1.0, 1.0, 1.0}, .ambient = 0.2, .diffuse = 0.5, .reflection = 0.3}));
    return scene;
}
