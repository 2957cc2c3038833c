// Every shortcut of the renderer leaves the 8-bit image exactly as it was.
//
// The renderer skips work: the tree and the any-hit shadow test ask only the
// objects a ray can reach; the shader casts no shadow ray where diffuse == 0
// or there is no light and no mirror ray where reflection == 0; the
// exposure curve is left out when the exposure is 0; tiles go to several
// threads. plain_tracer.h does none of this. The images must be identical:
// not one 8-bit value may differ.
#include <doctest/doctest.h>

#include <string>

#include "core/renderer.h"
#include "tests/perf/plain_tracer.h"

TEST_SUITE("shortcuts") {
    TEST_CASE("the six scenes: every shortcut on, and the brute-force path, give the plain tracer's image") {
        for (const std::string name : {"example1", "example2", "example3", "example4", "example5", "main"}) {
            CAPTURE(name);
            const rt::Scene scene = rt::test::scene_at(name, 640, 480);
            const rt::Image plain = rt::test::plain_render(scene);
            rt::RenderOptions fast;
            fast.threads = 2;
            CHECK(rt::test::differing_pixels(rt::render(scene, fast), plain) == 0);
            const rt::Scene small = rt::test::scene_at(name, 320, 240);
            rt::RenderOptions brute;
            brute.threads = 1;
            brute.accelerate = false;
            CHECK(rt::test::differing_pixels(rt::render(small, brute), rt::test::plain_render(small)) == 0);
        }
    }

    TEST_CASE("generated scenes with a tree, mirrors and shadows: the same image") {
        for (const long long count : {10LL, 300LL, 1500LL}) {
            CAPTURE(count);
            const rt::Scene scene = rt::test::scene_at("random", 160, 120, {.count = count, .seed = 11});
            CHECK(rt::test::differing_pixels(rt::render(scene), rt::test::plain_render(scene)) == 0);
        }
    }

    TEST_CASE("scaled and moved scenes: the same image") {
        for (const std::string name : {"example5", "main"})
            for (const double scale : {1e-3, 1e4}) {
                CAPTURE(name);
                CAPTURE(scale);
                const rt::Scene scene =
                    rt::transformed(rt::test::scene_at(name, 160, 120), scale, rt::Vec3{1e3, -2e3, 5.0});
                CHECK(rt::test::differing_pixels(rt::render(scene), rt::test::plain_render(scene)) == 0);
            }
    }

    TEST_CASE("objects without diffuse light, without mirror, a scene without light: the same image") {
        // The shader's own shortcuts, checked on purpose-made scenes where
        // they are taken everywhere: diffuse == 0 with lights present, and
        // diffuse > 0 without any light.
        rt::Scene dark = rt::test::scene_at("main", 160, 120);
        rt::Scene flat = dark;
        flat.objects.clear();
        for (const rt::SceneObject& o : dark.objects) {
            rt::SceneObject copy = o;
            flat.add(std::visit(
                [](auto shape) -> rt::SceneObject {
                    shape.diffuse = 0.0;
                    shape.reflection = 0.0;
                    return shape;
                },
                copy.shape()));
        }
        dark.lights.clear();
        for (const rt::Scene* scene : {&dark, &flat})
            CHECK(rt::test::differing_pixels(rt::render(*scene), rt::test::plain_render(*scene)) == 0);
    }

    TEST_CASE("exposure 0 leaves every channel unchanged, bit for bit") {
        const rt::Vec3 c{0.1, 0.73, 1.0 / 3.0};
        const rt::Vec3 e = rt::expose(c, 0.0);
        CHECK(e.x == c.x);
        CHECK(e.y == c.y);
        CHECK(e.z == c.z);
    }
}
