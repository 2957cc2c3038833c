// The worked example of the scene page (exercises/en/09-scenes.md):
// a snowman with a hat on a snowy floor, and a mirror ball beside him.
#include "core/scene_registry.h"

RT_SCENE(my_first_scene, "a snowman and a mirror ball (worked example of the scene page)") {
    // The camera stands at (-9, -3, 2.5) and looks at the snowman's belly.
    rt::Scene scene(rt::Camera({-9.0, -3.0, 2.5}, {0.0, 0.0, 1.5}, 0.25 * rt::pi));
    scene.photo_exposure = 0.0;        // keep the colours as the shaders compute them
    scene.add_light({-4.0, -6.0, 8.0});  // one lamp, up high on the left

    // The floor: the plane z = 0 (n = (0, 0, 1), d = 0), bluish white snow.
    const rt::Vec3 snow{0.9, 0.95, 1.0};
    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = snow, .ambient = 0.2, .diffuse = 0.8}));

    // The snowman: three white spheres on top of each other.
    const rt::Object white_snow{.color = {1.0, 1.0, 1.0}, .ambient = 0.2, .diffuse = 0.8};
    scene.add(rt::Sphere({0.0, 0.0, 0.8}, 0.8, white_snow));
    scene.add(rt::Sphere({0.0, 0.0, 1.9}, 0.55, white_snow));
    scene.add(rt::Sphere({0.0, 0.0, 2.7}, 0.38, white_snow));

    // His hat: a box from the corner (-0.3, -0.3, 3.0) to the corner (0.3, 0.3, 3.5).
    const rt::Vec3 dark_grey{0.15, 0.15, 0.15};
    scene.add(rt::Box({-0.3, -0.3, 3.0}, {0.3, 0.3, 3.5}, {.color = dark_grey, .ambient = 0.2, .diffuse = 0.8}));

    // A mirror ball: a little colour of its own, mostly reflection.
    scene.add(rt::Sphere({-1.5, -2.0, 0.6}, 0.6, {.color = {1.0, 1.0, 1.0}, .ambient = 0.1, .reflection = 0.9}));

    // The sky: a plane far behind the snowman, facing the camera (n points to -x),
    // lit by nothing but its own colour (ambient 1, no diffuse light).
    const rt::Vec3 sky{0.55, 0.75, 1.0};
    scene.add(rt::Plane({-1.0, 0.0, 0.0}, 30.0, {.color = sky, .ambient = 1.0}));
    return scene;
}
