// Scene for exercises 9 and 10: two mirror spheres on a chessboard inside
// a grey room. Each sphere shows the room, the board and the other sphere.
#include "core/scene_registry.h"

RT_SCENE(example5, "two mirror spheres on a chessboard in a room (exercises 9 and 10)") {
    rt::Scene scene(rt::Camera({-7.5, -4.3, 3.0}, {0.0, 0.0, 1.0}, 0.25 * rt::pi));
    scene.photo_exposure = 3.0;
    scene.add_light({0.0, 0.0, 10.0});

    const rt::Vec3 black{0.0, 0.0, 0.0};
    const rt::Vec3 white{1.0, 1.0, 1.0};
    const rt::Vec3 gray{0.8, 0.8, 0.8};

    // The chessboard: 10 x 10 boxes of size 1 x 1 x 1, their tops at z = 0.
    const int n = 10;
    for (int i = 0; i < n; ++i) {
        const double x = 0.5 * n - i;
        for (int j = 0; j < n; ++j) {
            const double y = 0.5 * n - j;
            const rt::Vec3 color = (i + j) % 2 == 0 ? black : white;
            scene.add(rt::Box({x, y, -1.0}, {x + 1.0, y + 1.0, 0.0}, {.color = color, .ambient = 1.0}));
        }
    }

    // The walls and the ceiling of the room; each normal points into the room.
    const rt::Object wall{.color = gray, .ambient = 0.2, .diffuse = 0.8};
    scene.add(rt::Plane({-1.0, 0.0, 0.0}, 6.0, wall));
    scene.add(rt::Plane({0.0, -1.0, 0.0}, 6.0, wall));
    scene.add(rt::Plane({1.0, 0.0, 0.0}, 5.0, wall));
    scene.add(rt::Plane({0.0, 1.0, 0.0}, 5.0, wall));
    scene.add(rt::Plane({0.0, 0.0, -1.0}, 12.0, wall));

    // Two perfect mirrors: no colour of their own (ambient 0), all reflection.
    const rt::Object mirror{.color = white, .ambient = 0.0, .reflection = 1.0};
    scene.add(rt::Sphere({0.0, 2.0, 1.0}, 1.0, mirror));
    scene.add(rt::Sphere({0.0, -2.0, 1.0}, 1.0, mirror));
    return scene;
}
