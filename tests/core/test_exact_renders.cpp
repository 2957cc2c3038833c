// The reference build reproduces the images of the course's own Python
// program. tests/data/seed-renders/ holds them (see the README there).
// Limit: at most 0.01 % of the pixels differ, and none by more than one level.
#include <doctest/doctest.h>

#include <cstdlib>
#include <string>

#include "core/image.h"
#include "core/renderer.h"
#include "core/scene_registry.h"

namespace {

struct Difference {
    long long pixels = 0;  // pixels with any channel different
    int largest = 0;       // largest channel difference, in 8-bit levels
};

Difference compare(const rt::Image& a, const rt::Image& b) {
    Difference d;
    for (std::size_t k = 0; k < a.rgb.size(); k += 3) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(a.rgb[k + c]) - int(b.rgb[k + c])));
        if (worst > 0) ++d.pixels;
        d.largest = std::max(d.largest, worst);
    }
    return d;
}

}  // namespace

TEST_SUITE("exact renders") {
    TEST_CASE("render-reference matches the tutorial program's images") {
        for (const std::string name : {"example1", "example2", "example3", "example4", "example5", "main"}) {
            CAPTURE(name);
            const rt::SceneInfo* info = rt::find_scene(name);
            REQUIRE(info != nullptr);
            const rt::Image seed =
                rt::read_png(RT_TEST_DATA_DIR "/seed-renders/" + name + ".png", rt::PngFormat::rgb8_only);
            const rt::Image ours = rt::render(info->make({}));
            REQUIRE(ours.width == seed.width);
            REQUIRE(ours.height == seed.height);
            const Difference d = compare(ours, seed);
            const long long limit = (long long)ours.width * ours.height / 10000;  // 0.01 %
            MESSAGE(name << ": " << d.pixels << " pixels differ, largest difference " << d.largest);
            CHECK(d.pixels <= limit);
            CHECK(d.largest <= 1);
        }
    }
}
