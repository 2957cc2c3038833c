// A generated scene for the benchmarks: N random spheres and boxes above a
// floor, lit by two lights (render random --count N --seed S).
//
// However many objects there are, they fill the same region in front of the
// camera: their size shrinks like N^(-1/3), so the picture (and the share of
// pixels that see an object) stays about the same from 10 to 10^6 objects,
// and the render time shows what the search costs as N grows.
#include <cmath>

#include "core/random.h"
#include "core/scene_registry.h"

namespace {

// The region the objects' centres fill: x from 0 to 40, y from -20 to 20, z from 0 to 8.
constexpr double length = 40.0, width = 40.0, height = 8.0;

rt::Object random_look(rt::Random& random) {
    const rt::Vec3 color{random.uniform(0.2, 1.0), random.uniform(0.2, 1.0), random.uniform(0.2, 1.0)};
    if (random.uniform() < 0.2)  // one object in five is partly a mirror
        return {.color = color, .ambient = 0.1, .diffuse = 0.5, .reflection = 0.4};
    return {.color = color, .ambient = 0.2, .diffuse = 0.8};
}

}  // namespace

RT_SCENE(random, "N random spheres and boxes on a floor (--count N --seed S), for benchmarks") {
    rt::Scene scene(rt::Camera({-12.0, 0.0, 9.0}, {16.0, 0.0, 2.0}, 0.25 * rt::pi));
    scene.photo_exposure = 1.0;
    scene.add_light({-5.0, -15.0, 30.0});
    scene.add_light({10.0, 20.0, 25.0});
    scene.add(rt::Plane({0.0, 0.0, 1.0}, 0.0, {.color = {0.7, 0.7, 0.7}, .ambient = 0.2, .diffuse = 0.6, .reflection = 0.2}));

    rt::Random random(params.seed);
    const double cell = std::cbrt(length * width * height / double(params.count));  // room per object
    scene.objects.reserve(std::size_t(params.count) + 1);
    for (long long k = 0; k < params.count; ++k) {
        const rt::Vec3 centre{random.uniform(0.0, length), random.uniform(-0.5 * width, 0.5 * width),
                              random.uniform(0.0, height)};
        const rt::Object look = random_look(random);
        if (random.uniform() < 0.5) {
            scene.add(rt::Sphere(centre, cell * random.uniform(0.15, 0.4), look));
        } else {
            const rt::Vec3 half{cell * random.uniform(0.1, 0.35), cell * random.uniform(0.1, 0.35),
                                cell * random.uniform(0.1, 0.35)};
            scene.add(rt::Box(centre - half, centre + half, look));
        }
    }
    return scene;
}
