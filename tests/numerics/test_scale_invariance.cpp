// Every graded scene renders the same image when all its lengths are
// multiplied by S (1e-6 ... 1e6) or when it is moved far from the origin:
// at most 0.01 % of the pixels may differ (render --scale S --offset X,Y,Z).
// At 160 x 120 to keep the suite fast; bench/numerics renders 640 x 480.
#include <doctest/doctest.h>

#include <string>

#include "core/error.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "tests/numerics/image_difference.h"

using rt::Vec3;

namespace {

struct Placement {
    double scale;
    Vec3 offset;
};

const Placement placements[] = {
    {1e-6, {0, 0, 0}}, {1e-3, {0, 0, 0}}, {1e3, {0, 0, 0}},  {1e6, {0, 0, 0}},
    {1.0, {1e6, 1e6, 1e6}}, {1.0, {-1e6, 3e5, -1e6}}, {1e6, {1e6, 1e6, 1e6}}, {1e-3, {-1e2, 1e2, 1e1}},
};

rt::Image render_small(rt::Scene scene) {
    scene.camera = scene.camera.with_resolution(160, 120);
    rt::RenderStats stats;
    rt::Image image = rt::render(scene, {}, &stats);
    CHECK(stats.nan_pixels == 0);
    return image;
}

}  // namespace

TEST_SUITE("numerics: scale invariance") {
    TEST_CASE("the graded scenes look the same at every scale and far from the origin") {
        for (const std::string name : {"example1", "example2", "example3", "example4", "example5", "main", "cylinder_cone", "affine",
                                       "glass_sphere", "glass_box", "air_bubble"}) {
            const rt::SceneInfo* info = rt::find_scene(name);
            REQUIRE(info != nullptr);
            const rt::Scene scene = info->make({});
            const rt::Image base = render_small(scene);
            for (const Placement& at : placements) {
                CAPTURE(name);
                CAPTURE(at.scale);
                CAPTURE(at.offset);
                const rt::Image moved = render_small(rt::transformed(scene, at.scale, at.offset));
                const rt::numerics_test::Difference d = rt::numerics_test::compare(base, moved);
                if (d.pixels > 0) MESSAGE(name << " at scale " << at.scale << ", offset " << at.offset << ": "
                                          << d.pixels << " pixels differ, by up to " << d.largest);
                // 0.01 % of 160 x 120 pixels: 1.92, so at most one pixel may differ.
                CHECK(d.pixels * 10000 <= 160LL * 120);
            }
        }
    }

    TEST_CASE("extreme scales give no NaN pixel") {
        // Lengths of 1e-200 or 1e200 cannot be squared in a double: the
        // image is allowed to be wrong there, but never NaN and never a crash.
        // Where even the camera's direction cannot be computed, the scene is
        // refused with a SceneError that says so.
        for (const std::string name : {"example3", "example4", "example5", "main", "cylinder_cone", "affine", "glass_sphere",
                                       "air_bubble"}) {
            const rt::Scene scene = rt::find_scene(name)->make({});
            for (const double scale : {1e-300, 1e-200, 1e-160, 1e160, 1e200, 1e300}) {
                CAPTURE(name);
                CAPTURE(scale);
                try {
                    render_small(rt::transformed(scene, scale, {0, 0, 0}));
                } catch (const rt::SceneError& e) {
                    CHECK(std::string(e.what()).find("Camera") != std::string::npos);
                }
            }
        }
    }
}
