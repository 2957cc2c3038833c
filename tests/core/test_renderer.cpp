#include <doctest/doctest.h>

#include <cmath>

#include "core/renderer.h"
#include "core/scene_registry.h"

using rt::Vec3;

TEST_SUITE("renderer") {
    TEST_CASE("8-bit conversion truncates like numpy's astype(uint8), and clamps") {
        CHECK(rt::to_8bit(0.0) == 0);
        CHECK(rt::to_8bit(1.0) == 255);
        CHECK(rt::to_8bit(0.5) == 127);  // 127.5 -> 127, not rounded
        CHECK(rt::to_8bit(254.999 / 255.0) == 254);
        CHECK(rt::to_8bit(-0.25) == 0);
        CHECK(rt::to_8bit(7.0) == 255);
        CHECK(rt::to_8bit(std::nan("")) == 0);
    }

    TEST_CASE("photo exposure: 1 - exp(-x * e), and nothing when e = 0") {
        const Vec3 c{0.0, 1.0, 10.0};
        CHECK(rt::expose(c, 0.0) == c);
        const Vec3 e = rt::expose(c, 1.0);
        CHECK(e.x == 0.0);
        CHECK(e.y == doctest::Approx(1.0 - std::exp(-1.0)));
        CHECK(e.z < 1.0);
        CHECK(rt::expose(Vec3{0.5, 0.5, 0.5}, 3.0).x == doctest::Approx(1.0 - std::exp(-1.5)));
        // Brighter in, brighter out: the curve never changes the order.
        CHECK(rt::expose(Vec3{0.2, 0, 0}, 2.0).x < rt::expose(Vec3{0.3, 0, 0}, 2.0).x);
    }

    TEST_CASE("a pixel that sees nothing is black; one that sees an object gets its shader") {
        rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi, 64, 48));
        scene.photo_exposure = 0.0;
        scene.add(rt::Sphere({5, 0, 1}, 1.0, {.color = {0.25, 0.5, 1.0}}));
        CHECK(rt::trace_pixel(scene, 0, 0) == Vec3{0, 0, 0});
        CHECK(rt::trace_pixel(scene, 24, 32) == Vec3{0.25, 0.5, 1.0});
        const rt::Image image = rt::render(scene);
        const std::uint8_t* centre = image.pixel(24, 32);
        CHECK(int(centre[0]) == 63);
        CHECK(int(centre[1]) == 127);
        CHECK(int(centre[2]) == 255);
    }

    TEST_CASE("the image is the same for every number of threads") {
        const rt::SceneInfo* info = rt::find_scene("main");
        REQUIRE(info != nullptr);
        rt::Scene scene = info->make({});
        scene.camera = scene.camera.with_resolution(160, 120);
        rt::RenderOptions one;
        one.threads = 1;
        const rt::Image reference = rt::render(scene, one);
        for (int threads : {2, 3, 8}) {
            rt::RenderOptions many;
            many.threads = threads;
            CAPTURE(threads);
            CHECK(rt::render(scene, many).rgb == reference.rgb);
        }
    }

    TEST_CASE("progress is reported up to the last row") {
        rt::Scene scene(rt::Camera({-1, 0, 1}, {0, 0, 1}, 0.25 * rt::pi, 32, 24));
        int last_done = 0, total_seen = 0;
        rt::RenderOptions options;
        options.threads = 2;
        options.progress = [&](int done, int total) {
            CHECK(done >= last_done);
            last_done = done;
            total_seen = total;
        };
        rt::render(scene, options);
        CHECK(last_done == 24);
        CHECK(total_seen == 24);
    }
}
