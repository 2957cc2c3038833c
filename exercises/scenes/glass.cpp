// Scenes for sheet 12 (glass, exercises 22 to 24): glass in the room of
// example5, on a chessboard, so that the bent rays show the board's
// squares bent, shifted and turned upside down.
#include <algorithm>

#include "core/scene_registry.h"

namespace {

const rt::Vec3 white{1.0, 1.0, 1.0};

// Clear glass: no colour of its own, all its light reflected or let through
// (how much of each, Fresnel's equations decide: exercise 23).
const rt::Object glass{.color = white, .ambient = 0.0, .transparency = 1.0, .refractive_index = 1.5};

// example5's room with its chessboard, without its two mirror spheres.
rt::Scene room(const rt::SceneParams& params) {
    rt::Scene scene = rt::find_scene("example5")->make(params);
    std::erase_if(scene.objects, [](const rt::SceneObject& o) { return std::holds_alternative<rt::Sphere>(o.shape()); });
    return scene;
}

// The same room with a coarser board: 5 x 5 squares of 2 x 2 instead of
// 10 x 10 of 1 x 1. A ray in glass splits in two at every surface, and the
// grader asks every object for every ray (the plain scan): a quarter of the
// boxes keeps its pictures of these two scenes quick to render.
rt::Scene coarse_room(const rt::SceneParams& params) {
    rt::Scene scene = room(params);
    std::erase_if(scene.objects, [](const rt::SceneObject& o) { return std::holds_alternative<rt::Box>(o.shape()); });
    const rt::Vec3 black{0.0, 0.0, 0.0};
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) {
            const double x = 2.0 * i - 5.0, y = 2.0 * j - 5.0;
            const rt::Vec3 color = (i + j) % 2 == 0 ? black : white;
            scene.add(rt::Box({x, y, -1.0}, {x + 2.0, y + 2.0, 0.0}, {.color = color, .ambient = 1.0}));
        }
    return scene;
}

}  // namespace

RT_SCENE(glass_sphere, "a glass sphere on example5's chessboard: the board seen through it upside down (sheet 12)") {
    rt::Scene scene = room(params);
    scene.add(rt::Sphere({0.0, 0.0, 1.0}, 1.0, glass));
    // A red ball behind it, seen through the glass and beside it.
    scene.add(rt::Sphere({2.5, 1.5, 0.6}, 0.6, {.color = {1.0, 0.1, 0.1}, .ambient = 0.2, .diffuse = 0.8}));
    return scene;
}

RT_SCENE(glass_box, "a block of glass on a chessboard: the squares behind it shifted sideways (sheet 12)") {
    rt::Scene scene = coarse_room(params);
    scene.add(rt::Box({-1.0, -1.5, 0.05}, {0.2, 1.5, 1.8}, glass));  // just above the board: a face on a face would be a tie
    scene.add(rt::Sphere({2.0, 0.5, 0.6}, 0.6, {.color = {1.0, 0.1, 0.1}, .ambient = 0.2, .diffuse = 0.8}));
    return scene;
}

RT_SCENE(air_bubble, "a sphere of air in a block of glass: total internal reflection makes its rim a mirror (sheet 12)") {
    rt::Scene scene = coarse_room(params);
    scene.add(rt::Box({-1.5, -1.5, 0.05}, {1.5, 1.5, 2.45}, glass));
    // Air inside glass: its index relative to the glass around it is 1 / 1.5.
    rt::Object air = glass;
    air.refractive_index = 1.0 / 1.5;
    scene.add(rt::Sphere({0.0, 0.0, 1.25}, 0.9, air));
    return scene;
}
