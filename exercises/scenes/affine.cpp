// Scene for exercises 18 and 19 (sheet 11): four objects put into the scene
// by affine maps x -> A x + b. A sphere stretched into an ellipsoid, a unit
// cube sheared into a parallelepiped (a "Spat"), a box turned about the
// vertical and a cylinder tipped over: each is an ordinary shape in its own
// coordinates.
#include "core/scene_registry.h"

RT_SCENE(affine, "an ellipsoid, a parallelepiped, a turned box and a tipped cylinder (exercises 18 and 19)") {
    rt::Scene scene(rt::Camera({-1.0, -3.5, 3.0}, {5.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;
    scene.add_light({1.0, -8.0, 10.0});

    const rt::Object orange{.color = {1.0, 0.5, 0.1}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object violet{.color = {0.6, 0.3, 0.9}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object teal{.color = {0.1, 0.7, 0.7}, .ambient = 0.2, .diffuse = 0.8};
    const rt::Object pink{.color = {1.0, 0.4, 0.6}, .ambient = 0.2, .diffuse = 0.8};
    using rt::Mat3;

    // The unit sphere, stretched to half-axes 1.2, 0.6, 0.6 and turned 30
    // degrees about the vertical: an ellipsoid lying on the floor.
    const Mat3 stretch = Mat3::rotation({0, 0, 1}, rt::pi / 6.0) * Mat3::scaling(1.2, 0.6, 0.6);
    scene.add(rt::Transformed(rt::Sphere({0, 0, 0}, 1.0, orange), stretch, {4.0, 0.8, 0.6}));

    // The unit cube [0, 1]^3 with its edges mapped to three slanted vectors:
    // a parallelepiped spanned by the columns of A.
    const Mat3 spat = Mat3::columns({1.2, 0.2, 0.0}, {0.4, 0.9, 0.0}, {0.3, 0.3, 1.1});
    scene.add(rt::Transformed(rt::Box({0, 0, 0}, {1, 1, 1}, violet), spat, {6.0, -2.2, 0.0}));

    // A box turned by 40 degrees about the vertical.
    scene.add(rt::Transformed(rt::Box({-0.4, -0.4, 0.0}, {0.4, 0.4, 1.6}, teal), Mat3::rotation({0, 0, 1}, 0.7),
                              {7.5, 0.6, 0.0}));

    // An upright cylinder tipped over by 90 degrees about the x axis: it
    // lies on the floor, along y.
    scene.add(rt::Transformed(rt::Cylinder({0, 0, 0}, {0, 0, 1}, 0.35, -0.8, 0.8, pink), Mat3::rotation({1, 0, 0}, 0.5 * rt::pi),
                              {4.6, -1.6, 0.35}));

    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = {1.0, 1.0, 1.0}, .ambient = 0.2, .diffuse = 0.8}));
    return scene;
}
