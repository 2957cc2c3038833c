// A student who solves the exercises with the tutorial's own formulas
// (reference/tutorial/, the engine's shadow test) still gets exactly the
// tutorial program's images: the robust engine takes nothing away from the
// ordinary case. (Built against rt_naive_student instead of reference/.)
#include <doctest/doctest.h>

#include <string>

#include "core/image.h"
#include "core/renderer.h"
#include "core/scene_registry.h"
#include "tests/numerics/image_difference.h"

TEST_CASE("numerics: the tutorial's formulas with the engine reproduce the tutorial's images") {
    for (const std::string name : {"example1", "example2", "example3", "example4", "example5", "main"}) {
        CAPTURE(name);
        const rt::Image seed = rt::read_png(RT_TEST_DATA_DIR "/seed-renders/" + name + ".png", rt::PngFormat::rgb8_only);
        const rt::Image ours = rt::render(rt::find_scene(name)->make({}));
        const rt::numerics_test::Difference d = rt::numerics_test::compare(ours, seed);
        MESSAGE(name << ": " << d.pixels << " pixels differ, largest difference " << d.largest);
        CHECK(d.pixels * 10000 <= (long long)ours.width * ours.height);
        CHECK(d.largest <= 1);
    }
}
