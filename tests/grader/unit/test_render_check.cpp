// The grader's render loop gives exactly rt::render's pixels, and counts
// the pixels of every kind of object.
#include <doctest/doctest.h>

#include "core/renderer.h"
#include "core/scene_registry.h"
#include "grader/exercises.h"
#include "grader/images/render_check.h"

using namespace rt::grader;

TEST_SUITE("render check") {
    TEST_CASE("the same pixels as rt::render for every graded scene") {
        for (const GradedScene& s : graded_scenes()) {
            CAPTURE(s.name);
            rt::Scene scene = rt::find_scene(std::string(s.name))->make({});
            scene.camera = scene.camera.with_resolution(grading_width, grading_height);
            const CheckedRender checked = render_checked(scene, 2);
            const rt::Image image = rt::render(scene);
            CHECK(checked.image.rgb == image.rgb);
            CHECK(checked.nan_pixels == 0);
            CHECK(checked.infinite_pixels == 0);
            long long total = 0;
            for (long long c : checked.coverage) total += c;
            CHECK(total == grading_width * grading_height);
        }
    }

    TEST_CASE("one thread or many: the same") {
        rt::Scene scene = rt::find_scene("example5")->make({});
        scene.camera = scene.camera.with_resolution(64, 48);
        const CheckedRender one = render_checked(scene, 1), many = render_checked(scene, 5);
        CHECK(one.image.rgb == many.image.rgb);
        CHECK(one.coverage == many.coverage);
    }
}
